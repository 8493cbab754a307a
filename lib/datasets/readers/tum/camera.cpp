// The TUM RGB-D cameras: the published fr1/fr2/fr3 calibrations, or a camera file.
#include "datasets/common/text.hpp"
#include "datasets/readers/tum/tum.hpp"

namespace slamfuse::datasets {

std::optional<TumCamera> tum_camera_from_name(const std::string& folder) {
    const std::string name = folder_name(folder);
    if (name.find("freiburg1") != std::string::npos)
        return TumCamera{{517.3, 516.5, 318.6, 255.3}, {0.2624, -0.9531, -0.0054, 0.0026, 1.1633}, "fr1"};
    if (name.find("freiburg2") != std::string::npos)
        return TumCamera{{520.9, 521.0, 325.1, 249.7}, {0.2312, -0.7849, -0.0033, -0.0001, 0.9172}, "fr2"};
    if (name.find("freiburg3") != std::string::npos)
        return TumCamera{{535.4, 539.2, 320.1, 247.6}, {}, "fr3"};
    return std::nullopt;
}

TumCamera read_tum_camera(const std::string& path) {
    require_file(path, "camera file");
    const auto lines = read_lines(path);
    if (lines.size() != 1) throw DatasetError(path + ": expected one line 'fx fy cx cy [d0 d1 d2 d3 d4]'");
    const auto v = parse_numbers(lines[0], path);
    if (v.size() != 4 && v.size() != 9)
        throw DatasetError(path + ": " + std::to_string(v.size()) +
                           " numbers, expected 4 or 9 (fx fy cx cy [d0..d4])");
    return TumCamera{{v[0], v[1], v[2], v[3]}, {v.begin() + 4, v.end()}, path};
}

} // namespace slamfuse::datasets
