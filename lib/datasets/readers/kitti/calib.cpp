#include "datasets/readers/kitti/calib.hpp"

#include "datasets/common/matrices.hpp"
#include "datasets/common/text.hpp"

namespace slamfuse::datasets {

KittiCalib read_kitti_calib(const std::string& path) {
    require_file(path, "calibration file");
    KittiCalib c;
    c.path = path;
    for (const Line& line : read_lines(path)) {
        const auto colon = line.text.find(':');
        if (colon == std::string::npos)
            throw DatasetError(at(path, line.number) + ": expected 'KEY: values'");
        const std::string key = line.text.substr(0, colon);
        if (key == "calib_time") continue; // a date, not numbers
        c.values[key] = parse_numbers({line.number, line.text.substr(colon + 1)}, path);
    }
    return c;
}

const std::vector<double>& KittiCalib::get(const std::string& key, std::size_t count) const {
    const auto it = values.find(key);
    if (it == values.end()) throw DatasetError(path + ": no '" + key + "'");
    if (it->second.size() != count)
        throw DatasetError(path + ": '" + key + "' has " + std::to_string(it->second.size()) +
                           " numbers, expected " + std::to_string(count));
    return it->second;
}

Eigen::Isometry3d KittiCalib::rigid(const std::string& r_key, const std::string& t_key) const {
    const auto& R = get(r_key, 9);
    const auto& t = get(t_key, 3);
    return rigid_from_rows(R.data(), Eigen::Vector3d(t[0], t[1], t[2]));
}

Projection projection(const std::vector<double>& P) {
    return {P[0], P[5], P[2], P[6], P[3] / P[0]};
}

} // namespace slamfuse::datasets
