#include "datasets/readers/kitti/velodyne.hpp"

#include "datasets/common/text.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>

namespace slamfuse::datasets {

std::vector<stream::Point> read_velodyne_bin(const std::string& path, double period_s, std::uint16_t beams) {
    require_file(path, "Velodyne scan");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw DatasetError(path + ": cannot open");
    std::fseek(f.get(), 0, SEEK_END);
    const long size = std::ftell(f.get());
    std::fseek(f.get(), 0, SEEK_SET);
    if (size < 0 || size % 16 != 0)
        throw DatasetError(path + ": " + std::to_string(size) +
                           " bytes is not a whole number of 16-byte points");
    const std::size_t n = static_cast<std::size_t>(size) / 16;
    std::vector<float> raw(n * 4);
    if (n && std::fread(raw.data(), 16, n, f.get()) != n) throw DatasetError(path + ": read error");

    std::vector<stream::Point> points(n);
    std::uint16_t ring = 0;
    float prev_azimuth = 0;
    const float time_per_rad = static_cast<float>(period_s / (2 * std::numbers::pi));
    for (std::size_t i = 0; i < n; ++i) {
        const float x = raw[4 * i], y = raw[4 * i + 1], z = raw[4 * i + 2], r = raw[4 * i + 3];
        const float azimuth = std::atan2(y, x);
        if (i > 0 && prev_azimuth < 0 && azimuth >= 0 && azimuth - prev_azimuth < 1.5f && ring + 1 < beams)
            ++ring;
        prev_azimuth = azimuth;
        points[i] = {x, y, z, r, -azimuth * time_per_rad, ring, 0};
    }
    return points;
}

} // namespace slamfuse::datasets
