#pragma once
// Which of a stream's sensors a visual system tracks with, RGB-D, stereo or monocular: one choice shared
// by the built-in orb and the adapters of visual systems in their images (orb-slam2).
#include "stream/records.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace slamfuse::algorithm {

enum class VisualMode { Auto, Rgbd, Stereo, Mono };

/// The names of a `mode` parameter, and its help.
std::vector<std::pair<std::string, VisualMode>> visual_mode_names();
inline constexpr const char* kVisualModeHelp =
    "rgbd, stereo, mono, or auto: rgbd with a depth sensor, else stereo with a pair, else mono";

struct VisualRig {
    VisualMode mode = VisualMode::Mono;         // never Auto
    const stream::SensorInfo* camera = nullptr; // tracked: the depth's, else the pair's left, else the first
    const stream::SensorInfo* second = nullptr; // the depth sensor (Rgbd) or the right camera (Stereo)
};

/// The first depth sensor registered to a camera and the first stereo pair of two cameras decide: `asked`
/// Auto takes rgbd with such a depth, else stereo with such a pair, else mono. Throws
/// std::invalid_argument without a camera, or when `asked` needs a sensor the stream lacks.
VisualRig choose_visual_rig(const std::map<std::uint16_t, stream::SensorInfo>& sensors, VisualMode asked);

} // namespace slamfuse::algorithm
