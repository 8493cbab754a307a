#include "algorithm/visual_rig.hpp"

#include <stdexcept>

namespace slamfuse::algorithm {

std::vector<std::pair<std::string, VisualMode>> visual_mode_names() {
    return {{"auto", VisualMode::Auto},
            {"rgbd", VisualMode::Rgbd},
            {"stereo", VisualMode::Stereo},
            {"mono", VisualMode::Mono}};
}

VisualRig choose_visual_rig(const std::map<std::uint16_t, stream::SensorInfo>& sensors, VisualMode asked) {
    const auto camera = [&](std::uint16_t id) -> const stream::SensorInfo* {
        const auto it = sensors.find(id);
        return it != sensors.end() && it->second.kind == stream::SensorKind::Camera ? &it->second : nullptr;
    };
    const stream::SensorInfo *first_camera = nullptr, *depth = nullptr, *pair = nullptr;
    for (const auto& [id, s] : sensors) {
        if (s.kind == stream::SensorKind::Camera && !first_camera) first_camera = &s;
        if (s.kind == stream::SensorKind::Depth && !depth && s.members.size() == 1 && camera(s.members[0]))
            depth = &s;
        if (s.kind == stream::SensorKind::StereoPair && !pair && s.members.size() == 2 &&
            camera(s.members[0]) && camera(s.members[1]))
            pair = &s;
    }
    if (!first_camera) throw std::invalid_argument("no camera in the stream");
    VisualRig rig;
    rig.mode = asked != VisualMode::Auto ? asked
               : depth                   ? VisualMode::Rgbd
               : pair                    ? VisualMode::Stereo
                                         : VisualMode::Mono;
    if (rig.mode == VisualMode::Rgbd && !depth)
        throw std::invalid_argument("mode=rgbd needs a depth sensor registered to a camera");
    if (rig.mode == VisualMode::Stereo && !pair)
        throw std::invalid_argument("mode=stereo needs a stereo-pair sensor of two cameras");
    if (rig.mode == VisualMode::Rgbd) {
        rig.camera = camera(depth->members[0]);
        rig.second = depth;
        if (depth->width != rig.camera->width || depth->height != rig.camera->height)
            throw std::invalid_argument("the depth image is not the size of its camera's");
    } else {
        rig.camera = pair ? camera(pair->members[0]) : first_camera;
        if (rig.mode == VisualMode::Stereo) rig.second = camera(pair->members[1]);
    }
    return rig;
}

} // namespace slamfuse::algorithm
