// orb relocalises after a dark window (issue 22): TUM fr3/teddy with frames 60-89 darkened by -250
// (slam-fuzz native config), in RGB-D mode. No feature survives the darkness, so tracking is lost at
// frame 60; from frame 90 on the images are the dataset's own again, and orb must find its map again by
// place recognition and pose every frame to the end, as accurately as it tracks the undarkened slice.
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fstream>
#include <sstream>

using namespace slamfuse;
using namespace slamfuse::test;
using namespace slamfuse::test::orb;

namespace {

/// Frames of `run` with an event of `kind`.
std::vector<std::uint64_t> frames_with(const RunOutput& run, stream::EventKind kind) {
    std::vector<std::uint64_t> out;
    for (const auto& [frame, kinds] : run.events)
        for (auto k : kinds)
            if (k == kind) out.push_back(frame);
    return out;
}

/// frame -> APE (metres) from slam-eval's --per-frame CSV (columns time,frame,ape,...).
std::map<std::uint64_t, double> per_frame_ape(const std::string& csv) {
    std::ifstream in(csv);
    std::map<std::uint64_t, double> ape;
    std::string line;
    std::getline(in, line);
    REQUIRE(line.rfind("time,frame,ape,", 0) == 0);
    while (std::getline(in, line)) {
        std::istringstream cells(line);
        std::string time, frame, value;
        std::getline(cells, time, ',');
        std::getline(cells, frame, ',');
        std::getline(cells, value, ',');
        if (!value.empty()) ape[std::stoull(frame)] = std::stod(value);
    }
    return ape;
}

} // namespace

TEST_CASE("orb rgbd: teddy darkened over frames 60-89 is lost at 60 and relocalised from 90 on") {
    const std::string dir = temp_dir();
    {
        std::ofstream config(dir + "/dark.json");
        config << R"({"schema": "slamfuse.fuzz/1", "rules": [{"kinds": ["camera"],
                     "frames": {"ranges": [[60, 89]]},
                     "perturb": [{"kind": "brightness", "delta": -250}]}]})";
    }
    const std::string& clean = converted("tum '" + data_dir("tum/rgbd_dataset_freiburg3_teddy") + "'");
    const Run fuzz =
        sh(bin("slam-fuzz") + " -c '" + dir + "/dark.json' < '" + clean + "' > '" + dir + "/dark.slam'");
    REQUIRE_MESSAGE(fuzz.exit_code == 0, fuzz.err);
    const std::string out = run_orb(dir + "/dark.slam", "--param mode=rgbd");
    const RunOutput run = read_run_output(out);
    CHECK(run.complete);

    // Lost once, at the first dark frame; relocalised once, within the first frames after the darkness.
    const auto lost = frames_with(run, stream::EventKind::TrackingLost);
    const auto relocalised = frames_with(run, stream::EventKind::Relocalised);
    REQUIRE(lost.size() == 1);
    CHECK(lost[0] == 60);
    REQUIRE(relocalised.size() == 1);
    CHECK(relocalised[0] >= 90);
    CHECK(relocalised[0] <= 92);
    // Poses: frames 0-59 and, after the darkness, every one of frames relocalised[0]..156.
    int before = 0, dark = 0, after = 0;
    for (const auto& [frame, pose] : run.poses)
        (frame < 60 ? before : frame < 90 ? dark : after) += 1;
    CHECK(before == 60);
    CHECK(dark == 0);
    CHECK(after == static_cast<int>(157 - relocalised[0]));

    // Accuracy against the TUM ground truth, SE(3) alignment over every posed frame. Undarkened, orb
    // tracks the slice at 5.7 mm ATE with a largest APE of 12.6 mm (measured before relocalisation was
    // changed, and unchanged by it); a relocalised trajectory must stay within twice those: the map
    // is found again, not a new one started (a restart from the identity would be off by the 0.3 m the
    // camera moved in the dark).
    const nlohmann::json j = evaluate(out, "--per-frame '" + dir + "/dark.csv'");
    CHECK(ate(j) < 0.0114);
    MESSAGE("orb rgbd teddy, dark 60-89: ATE " << ate(j) << " m over " << j["pairs"] << " pairs");
    const auto ape = per_frame_ape(dir + "/dark.csv");
    double worst_after = 0;
    int evaluated_after = 0;
    for (const auto& [frame, e] : ape)
        if (frame >= 90) worst_after = std::max(worst_after, e), ++evaluated_after;
    MESSAGE("largest APE after the darkness: " << worst_after << " m over " << evaluated_after << " frames");
    CHECK(evaluated_after == after);
    CHECK(worst_after < 0.0252);
}
