#include "bag/points.hpp"

#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace slamfuse::bag {

namespace {

// 1-8 as sensor_msgs/PointField; 9 and 10 as PCL (pcl::PCLPointField), for PCD files.
enum : std::uint8_t {
    kInt8 = 1,
    kUint8,
    kInt16,
    kUint16,
    kInt32,
    kUint32,
    kFloat32,
    kFloat64,
    kInt64,
    kUint64
};

template <class T> double load(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
}

double read(const std::uint8_t* point, const PointFieldDesc& f) {
    const std::uint8_t* p = point + f.offset;
    switch (f.datatype) {
    case kInt8:
        return load<std::int8_t>(p);
    case kUint8:
        return load<std::uint8_t>(p);
    case kInt16:
        return load<std::int16_t>(p);
    case kUint16:
        return load<std::uint16_t>(p);
    case kInt32:
        return load<std::int32_t>(p);
    case kUint32:
        return load<std::uint32_t>(p);
    case kFloat32:
        return load<float>(p);
    case kInt64:
        return load<std::int64_t>(p);
    case kUint64:
        return load<std::uint64_t>(p);
    default:
        return load<double>(p);
    }
}

/// An integer field exactly (a 64-bit stamp in ns does not fit a double's 53 bits).
std::int64_t read_integer(const std::uint8_t* point, const PointFieldDesc& f) {
    std::int64_t v = 0;
    if (f.datatype == kInt64 || f.datatype == kUint64)
        std::memcpy(&v, point + f.offset, sizeof v);
    else
        v = static_cast<std::int64_t>(read(point, f));
    return v;
}

bool is_float(std::uint8_t type) {
    return type == kFloat32 || type == kFloat64;
}

} // namespace

std::uint32_t size_of_datatype(std::uint8_t type) {
    switch (type) {
    case kInt8:
    case kUint8:
        return 1;
    case kInt16:
    case kUint16:
        return 2;
    case kInt32:
    case kUint32:
    case kFloat32:
        return 4;
    case kFloat64:
    case kInt64:
    case kUint64:
        return 8;
    default:
        throw std::invalid_argument("point field datatype " + std::to_string(type) + " is unknown");
    }
}

std::vector<CloudPoint> decode_points(const std::uint8_t* data, std::size_t size, std::uint32_t rows,
                                      std::uint32_t cols, std::size_t row_step, std::uint32_t point_step,
                                      const std::vector<PointFieldDesc>& fields, std::int64_t stamp_ns) {
    std::optional<PointFieldDesc> x, y, z, intensity, reflectivity, ring, time;
    for (const auto& f : fields) {
        if (f.offset + size_of_datatype(f.datatype) > point_step)
            throw std::invalid_argument("point field " + f.name + " lies outside the point");
        if (f.name == "x")
            x = f;
        else if (f.name == "y")
            y = f;
        else if (f.name == "z")
            z = f;
        else if (f.name == "intensity")
            intensity = f;
        else if (f.name == "reflectivity")
            reflectivity = f;
        else if (f.name == "ring")
            ring = f;
        else if (f.name == "time" || f.name == "t" || f.name == "timestamp")
            time = f;
    }
    if (!intensity) intensity = reflectivity;
    if (!x || !y || !z) throw std::invalid_argument("points have no x, y, z fields");
    if ((rows > 0 && cols > 0) && (row_step < std::size_t(cols) * point_step ||
                                   size < row_step * (rows - 1) + std::size_t(cols) * point_step))
        throw std::invalid_argument("point data is shorter than its points");
    const double stamp_s = double(stamp_ns / 1000000000) + 1e-9 * double(stamp_ns % 1000000000);
    std::vector<CloudPoint> out;
    out.reserve(std::size_t(rows) * cols);
    for (std::uint32_t r = 0; r < rows; ++r)
        for (std::uint32_t c = 0; c < cols; ++c) {
            const std::uint8_t* p = data + std::size_t(r) * row_step + std::size_t(c) * point_step;
            CloudPoint q;
            q.x = float(read(p, *x));
            q.y = float(read(p, *y));
            q.z = float(read(p, *z));
            if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
            if (q.x == 0 && q.y == 0 && q.z == 0) continue;
            if (intensity) q.intensity = float(read(p, *intensity));
            if (ring) q.ring = std::uint16_t(read(p, *ring));
            if (time && is_float(time->datatype)) {
                const double v = read(p, *time);
                q.time = float(time->name == "timestamp" ? v - stamp_s : v);
            } else if (time) {
                const std::int64_t v = read_integer(p, *time);
                q.time = float(double(time->name == "timestamp" ? v - stamp_ns : v) * 1e-9);
            }
            out.push_back(q);
        }
    return out;
}

} // namespace slamfuse::bag
