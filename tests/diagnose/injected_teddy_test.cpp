// The cause of a failure on real images: TUM fr3/teddy with frames 60-89 darkened by -250 (slam-fuzz's
// native config) through orb. Expected onset values come from tests/diagnose/reference_onset.py, its own
// reader of the enriched stream; the lost frames from the stream's own events.
#include "injected.hpp"

#include <doctest/doctest.h>

using namespace slamfuse::test;

namespace {

std::size_t index_of(const nlohmann::json& metrics, const std::string& name) {
    for (std::size_t i = 0; i < metrics.size(); ++i)
        if (metrics[i]["metric"] == name) return i;
    return metrics.size();
}

} // namespace

TEST_CASE("diagnose: teddy darkened at frames 60-89 makes orb lose track: the brightness perturbation is the "
          "cause") {
    const InjectedRun injected(
        "tum " + data_dir("tum/rgbd_dataset_freiburg3_teddy"),
        R"({"schema": "slamfuse.fuzz/1", "rules": [{"name": "dark", "kinds": ["camera"],
              "frames": {"ranges": [[60, 89]]}, "perturb": [{"kind": "brightness", "delta": -250}]}]})",
        "orb");
    INFO(injected.run.err);
    REQUIRE(injected.run.exit_code == 0);
    const auto& j = injected.diagnosis;
    const std::string reference = "python3 " SLAMFUSE_SOURCE_DIR "/tests/diagnose/reference_onset.py " +
                                  injected.dir + "/enriched.slf 60";
    const Run ref_run = sh(reference);
    REQUIRE(ref_run.exit_code == 0);
    const nlohmann::json ref = nlohmann::json::parse(ref_run.out);
    CHECK(ref["perturbation_first"]["brightness"] == 60);

    // The lost frames from the stream's events: from tracking-lost to the frame before the next
    // relocalised event, else to the end of the run.
    long lost_first = -1, lost_last = j["last_frame"].get<long>();
    for (const auto& e : ref["events"]) {
        const long frame = e[0].get<long>();
        if (e[1] == "tracking-lost" && lost_first < 0) lost_first = frame;
        if (e[1] == "relocalised" && lost_first >= 0 && frame > lost_first) {
            lost_last = frame - 1;
            break;
        }
    }
    REQUIRE(lost_first == 60); // the first dark frame: 0 ORB features
    // orb relocalises once the images are usable again (frame 90, or within two frames of it), so the
    // failure window ends where the darkness ends.
    CHECK(lost_last >= 89);
    CHECK(lost_last <= 91);
    const nlohmann::json* w = nullptr;
    for (const auto& x : j["windows"])
        if (x["onset_frame"] == lost_first) w = &x;
    REQUIRE(w);
    CHECK((*w)["lost_first"] == lost_first);
    CHECK((*w)["lost_last"] == lost_last);
    // One window for the whole failure: 10 frames (--window) before the loss to 10 after the relocalised
    // frame, with both events; the dark frames are not part of the baseline outside it.
    const long first = lost_first - 10, last = lost_last + 1 + 10;
    CHECK((*w)["first_frame"] == first);
    CHECK((*w)["last_frame"] == last);
    bool lost_event = false, relocalised_event = false;
    for (const auto& e : (*w)["events"]) {
        lost_event = lost_event || (e["kind"] == "tracking-lost" && e["frame"] == lost_first);
        relocalised_event = relocalised_event || (e["kind"] == "relocalised" && e["frame"] == lost_last + 1);
    }
    CHECK(lost_event);
    CHECK(relocalised_event);
    const Run base_run = sh(reference + " --window " + std::to_string(first) + " " + std::to_string(last));
    REQUIRE(base_run.exit_code == 0);
    const nlohmann::json base = nlohmann::json::parse(base_run.out);
    for (const auto& m : (*w)["metrics"]) {
        const std::string name = m["metric"];
        if (!base["metrics"].contains(name)) continue;
        INFO(name);
        CHECK(m["baseline_mean"].get<double>() ==
              doctest::Approx(base["metrics"][name]["baseline_mean"].get<double>()).epsilon(1e-9));
        CHECK(m["baseline_std"].get<double>() ==
              doctest::Approx(base["metrics"][name]["baseline_std"].get<double>()).epsilon(1e-9));
    }
    CHECK(index_of((*w)["metrics"], "perturbed_brightness") == 0); // 0 on every baseline frame
    for (const auto& m : (*w)["metrics"])
        if (m["metric"] == "perturbed_brightness") CHECK(m["baseline_mean"].get<double>() == 0);

    // The prime suspect is the perturbation that began with the failure, and it heads the causes.
    REQUIRE(!(*w)["causes"].empty());
    CHECK((*w)["causes"][0]["kind"] == "perturbation");
    CHECK((*w)["causes"][0]["name"] == "brightness(delta=-250)");
    CHECK((*w)["causes"][0]["frame"] == 60);
    const std::string headline = "frames " + std::to_string(lost_first) + "-" + std::to_string(lost_last) +
                                 " lost: brightness(delta=-250) began at frame 60";
    CHECK((*w)["headline"] == headline);
    CHECK(j["headline"] == headline); // from the window, not from the whole-run correlation
    CHECK(j["correlation_headline"].get<std::string>().rfind("most correlated with lost over the run: ", 0) ==
          0);
    CHECK(injected.run.out.find(headline) != std::string::npos);

    // The metrics: the perturbation's indicator, then brightness (what it acts on) before its consequences.
    const auto& metrics = (*w)["metrics"];
    CHECK(index_of(metrics, "perturbed_brightness") == 0);
    CHECK(index_of(metrics, "brightness") == 1);
    CHECK(index_of(metrics, "brightness") < index_of(metrics, "sharpness"));
    CHECK(index_of(metrics, "brightness") < index_of(metrics, "keypoints"));
    CHECK(index_of(metrics, "sharpness") < metrics.size());
    // Onset changes as the reference computes them from the stream's metric records.
    for (const auto& m : metrics) {
        const std::string name = m["metric"];
        if (!ref["metrics"].contains(name)) continue; // the perturbation indicators are diagnose's own
        const auto& r = ref["metrics"][name];
        INFO(name);
        CHECK(m["onset_before_mean"].get<double>() ==
              doctest::Approx(r["before_mean"].get<double>()).epsilon(1e-9));
        CHECK(m["onset_after_mean"].get<double>() ==
              doctest::Approx(r["after_mean"].get<double>()).epsilon(1e-9));
        CHECK(m["onset_spread"].get<double>() == doctest::Approx(r["spread"].get<double>()).epsilon(1e-9));
        CHECK(m["onset_z"].get<double>() == doctest::Approx(r["z"].get<double>()).epsilon(1e-9));
        CHECK(m["moved"] == r["moved"]);
    }
    // Darkness by -250 leaves almost nothing: brightness falls by more than 20 of its spreads before.
    CHECK(ref["metrics"]["brightness"]["z"].get<double>() < -20);
    CHECK(ref["metrics"]["brightness"]["moved"] == 0);
}
