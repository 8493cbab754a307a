// The issue's injected-failure runs through the real tools: slam-fuzz spoils a window of a synthetic
// sequence, a real algorithm degrades there, and slam-diagnose must find a window on it and rank the
// spoiled input first. Compiled only when the tools and algorithms it needs are built (CMakeLists.txt).
#include "injected.hpp"

#include <doctest/doctest.h>
#include <fstream>

using namespace slamfuse::test;

TEST_CASE("diagnose: LiDAR point dropout in frames 70-110 makes ndt fail there, point count ranks first") {
    const InjectedRun injected(
        "synthetic --sensors lidar --frames 140 --trajectory figure-eight --seed 1",
        R"({"schema": "slamfuse.fuzz/1", "seed": 5, "rules": [{"name": "dropout", "kinds": ["lidar"],
              "frames": {"ranges": [[70, 110]]}, "perturb": [{"kind": "dropout", "probability": 0.97}]}]})",
        "ndt");
    INFO(injected.run.err);
    REQUIRE(injected.run.exit_code == 0);
    const auto& j = injected.diagnosis;
    CHECK(j["frames"] == 140);
    CHECK(j["algorithm"] == "ndt");
    CHECK(j["primary_error"] == "rpe");
    // 97% of the points gone: NDT's local error rises inside the window (it recovers after it).
    CHECK(some_window_overlaps(j, 70, 110));
    REQUIRE(!j["most_correlated"]["inputs"].empty());
    CHECK(j["most_correlated"]["inputs"][0] == "lidar_points");
    REQUIRE(!j["most_correlated"]["perturbations"].empty());
    CHECK(j["most_correlated"]["perturbations"][0] == "perturbed_dropout");
    // Fewer points, more error: the correlation with the point count is negative.
    for (const auto& c : j["correlations"])
        if (c["error"] == "rpe" && c["metric"] == "lidar_points")
            CHECK(c["best"]["spearman"].get<double>() < -0.3);
}
