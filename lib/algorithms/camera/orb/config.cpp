#include "algorithms/camera/orb/config.hpp"

#include <stdexcept>

namespace slamfuse::algorithms::orb {

Mode mode_from_string(const std::string& name) {
    if (name == "auto") return Mode::Auto;
    if (name == "rgbd") return Mode::Rgbd;
    if (name == "stereo") return Mode::Stereo;
    if (name == "mono") return Mode::Mono;
    throw std::invalid_argument("orb: mode '" + name + "' is none of auto, rgbd, stereo, mono");
}

std::string to_string(Mode mode) {
    switch (mode) {
    case Mode::Auto:
        return "auto";
    case Mode::Rgbd:
        return "rgbd";
    case Mode::Stereo:
        return "stereo";
    case Mode::Mono:
        return "mono";
    }
    return "?";
}

} // namespace slamfuse::algorithms::orb
