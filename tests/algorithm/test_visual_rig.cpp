// Which sensors a visual system tracks with (orb, orb-slam2): the mode from the stream's sensors or as
// asked, and the errors when a stream cannot serve the mode asked. Sensor sets written out by hand.
#include "algorithm/visual_rig.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace slamfuse;
using algorithm::choose_visual_rig;
using algorithm::VisualMode;

namespace {

stream::SensorInfo sensor(std::uint16_t id, stream::SensorKind kind,
                          std::vector<std::uint16_t> members = {}) {
    stream::SensorInfo s;
    s.id = id;
    s.kind = kind;
    s.width = 640, s.height = 480;
    s.members = std::move(members);
    return s;
}

using Sensors = std::map<std::uint16_t, stream::SensorInfo>;
constexpr auto Camera = stream::SensorKind::Camera, Depth = stream::SensorKind::Depth,
               Pair = stream::SensorKind::StereoPair, Lidar = stream::SensorKind::Lidar;

} // namespace

TEST_CASE("auto: rgbd with a depth registered to a camera, else stereo with a pair, else mono") {
    const Sensors rgbd{{1, sensor(1, Camera)}, {2, sensor(2, Depth, {1})}};
    auto rig = choose_visual_rig(rgbd, VisualMode::Auto);
    CHECK(rig.mode == VisualMode::Rgbd);
    CHECK(rig.camera->id == 1);
    CHECK(rig.second->id == 2);

    const Sensors stereo{{3, sensor(3, Camera)}, {4, sensor(4, Camera)}, {5, sensor(5, Pair, {4, 3})}};
    rig = choose_visual_rig(stereo, VisualMode::Auto);
    CHECK(rig.mode == VisualMode::Stereo);
    CHECK(rig.camera->id == 4); // the pair's left, not the first camera by id
    CHECK(rig.second->id == 3);

    const Sensors mono{{7, sensor(7, Lidar)}, {8, sensor(8, Camera)}, {9, sensor(9, Camera)}};
    rig = choose_visual_rig(mono, VisualMode::Auto);
    CHECK(rig.mode == VisualMode::Mono);
    CHECK(rig.camera->id == 8);
    CHECK(rig.second == nullptr);
}

TEST_CASE("a mode asked is kept; mono on a stereo stream tracks the pair's left camera") {
    const Sensors all{{1, sensor(1, Camera)},
                      {2, sensor(2, Camera)},
                      {3, sensor(3, Pair, {2, 1})},
                      {4, sensor(4, Depth, {1})}};
    CHECK(choose_visual_rig(all, VisualMode::Auto).mode == VisualMode::Rgbd);
    const auto stereo = choose_visual_rig(all, VisualMode::Stereo);
    CHECK(stereo.mode == VisualMode::Stereo);
    CHECK(stereo.camera->id == 2);
    const auto mono = choose_visual_rig(all, VisualMode::Mono);
    CHECK(mono.camera->id == 2);
    CHECK(mono.second == nullptr);
}

TEST_CASE("streams that cannot serve the mode asked") {
    CHECK_THROWS_WITH_AS(choose_visual_rig(Sensors{{1, sensor(1, Lidar)}}, VisualMode::Auto),
                         "no camera in the stream", std::invalid_argument);
    const Sensors mono{{1, sensor(1, Camera)}};
    CHECK_THROWS_WITH_AS(choose_visual_rig(mono, VisualMode::Rgbd),
                         "mode=rgbd needs a depth sensor registered to a camera", std::invalid_argument);
    CHECK_THROWS_WITH_AS(choose_visual_rig(mono, VisualMode::Stereo),
                         "mode=stereo needs a stereo-pair sensor of two cameras", std::invalid_argument);
    // A depth registered to no camera, a pair with a LiDAR in it: neither counts.
    const Sensors odd{{1, sensor(1, Camera)},
                      {2, sensor(2, Depth, {9})},
                      {3, sensor(3, Lidar)},
                      {4, sensor(4, Pair, {1, 3})}};
    CHECK(choose_visual_rig(odd, VisualMode::Auto).mode == VisualMode::Mono);
    Sensors small = {{1, sensor(1, Camera)}, {2, sensor(2, Depth, {1})}};
    small[2].width = 320;
    CHECK_THROWS_WITH_AS(choose_visual_rig(small, VisualMode::Auto),
                         "the depth image is not the size of its camera's", std::invalid_argument);
}
