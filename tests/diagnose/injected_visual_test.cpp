// A visual algorithm losing track where slam-fuzz darkens the images: slam-convert synthetic (RGB-D) |
// slam-fuzz | slam-run orb | slam-eval | slam-diagnose, all real.
#include "injected.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <sstream>

using namespace slamfuse::test;

TEST_CASE("diagnose: darkened frames 50-70 make orb lose track there, brightness ranks first") {
    const InjectedRun injected(
        "synthetic --sensors rgbd --frames 120 --speed 1 --rate 30 --size 10 --seed 1",
        R"({"schema": "slamfuse.fuzz/1", "rules": [{"name": "dark", "kinds": ["camera"],
              "frames": {"ranges": [[50, 70]]}, "perturb": [{"kind": "brightness", "delta": -200}]}]})",
        "orb");
    INFO(injected.run.err);
    REQUIRE(injected.run.exit_code == 0);
    const std::string& dir = injected.dir;
    const auto& j = injected.diagnosis;
    CHECK(j["algorithm"] == "orb");
    // Every frame is in the diagnosis, the lost ones too (slam-eval emits their input metrics).
    CHECK(j["frames"] == 120);
    // Brightness -200 leaves at most 55 grey levels of a mean of ~75: ORB finds nothing and reports lost.
    bool lost_inside = false;
    for (const auto& e : j["events"])
        if (e["kind"] == "tracking-lost" && e["frame"].get<int>() >= 50 && e["frame"].get<int>() <= 70)
            lost_inside = true;
    CHECK(lost_inside);
    CHECK(some_window_overlaps(j, 50, 70));
    CHECK(j["primary_error"] == "lost");
    REQUIRE(!j["most_correlated"]["inputs"].empty());
    // Darkening also takes contrast, sharpness and keypoints down with it; ranked by the point-biserial
    // correlation with the lost frames, brightness (the quantity perturbed) comes first.
    CHECK(j["most_correlated"]["inputs"][0] == "brightness");
    // Perfect separation: the k lost frames of the n with a defined state have the k lowest brightness
    // ranks, for which Spearman's rho is -sqrt(3 k (n - k) / (n^2 - 1)) (Pearson of an indicator and ranks).
    const auto* b = [&]() -> const nlohmann::json* {
        for (const auto& c : j["correlations"])
            if (c["error"] == "lost" && c["metric"] == "brightness") return &c;
        return nullptr;
    }();
    REQUIRE(b);
    std::istringstream data(text_of(dir + "/diag/plots/data/frames.dat"));
    std::string line;
    std::getline(data, line);
    double k = 0, n = 0;
    while (std::getline(data, line)) {
        const std::string lost = line.substr(line.find_last_of(' ') + 1);
        if (lost == "NaN") continue;
        n += 1;
        k += std::stod(lost);
    }
    INFO("lost " << k << " of " << n);
    CHECK(k >= 10);
    CHECK(std::abs((*b)["best"]["spearman"].get<double>()) ==
          doctest::Approx(std::sqrt(3 * k * (n - k) / (n * n - 1))));
    CHECK((*b)["best"]["pearson"].get<double>() < -0.95);
    REQUIRE(!j["most_correlated"]["perturbations"].empty());
    CHECK(j["most_correlated"]["perturbations"][0] == "perturbed_brightness");
}
