// The parallax a monocular two-view initialisation needs, by the baseline's direction (two_view.hpp):
// 1 degree (init_forward_parallax_deg) within 30 degrees of the optical axis, forward or backward, else
// 3 degrees (init_parallax_deg). Directions built from angles written here.
#include "algorithms/camera/orb/two_view.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <numbers>

using slamfuse::algorithms::orb::needed_parallax_deg;
using slamfuse::algorithms::orb::OrbConfig;

namespace {
/// A unit baseline `deg` off the optical axis (z), in the x-z plane, scaled by `length`.
Eigen::Vector3d off_axis(double deg, double length = 1) {
    const double a = deg * std::numbers::pi / 180;
    return length * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
}
} // namespace

TEST_CASE(
    "orb two views: a forward or backward baseline needs 1 degree of parallax, one across the image 3") {
    const OrbConfig config; // defaults: 3 and 1
    CHECK(needed_parallax_deg(off_axis(0), config) == 1);
    CHECK(needed_parallax_deg(off_axis(180, 0.2), config) == 1); // backward, any length
    CHECK(needed_parallax_deg(off_axis(29), config) == 1);
    CHECK(needed_parallax_deg(off_axis(31), config) == 3);
    CHECK(needed_parallax_deg(off_axis(151), config) == 1);
    CHECK(needed_parallax_deg(off_axis(90), config) == 3);
    // Teddy's mirrored initialisation moved the camera (+0.78, +0.07, +0.62): 52 degrees off the axis.
    CHECK(needed_parallax_deg(Eigen::Vector3d(0.78, 0.07, 0.62), config) == 3);
    CHECK(needed_parallax_deg(Eigen::Vector3d(0, 0.45, 0.89), config) == 1); // 26.8 degrees, in y-z
    OrbConfig other;
    other.init_parallax_deg = 5, other.init_forward_parallax_deg = 0.5;
    CHECK(needed_parallax_deg(off_axis(10), other) == 0.5);
    CHECK(needed_parallax_deg(off_axis(60), other) == 5);
}
