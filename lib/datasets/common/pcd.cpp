#include "datasets/common/pcd.hpp"

#include "bag/points.hpp"
#include "bag/stream.hpp"
#include "datasets/common/pcd_codec.hpp"
#include "datasets/common/text.hpp"
#include "modules/modules.hpp"
#include "stream/output_file.hpp"

#include <system_error>

namespace slamfuse::datasets {

namespace {

const PcdModule& pcd_module() {
    try {
        return modules::get<PcdModule>("pcd");
    } catch (const modules::ModuleError& e) {
        throw DatasetError(e.what());
    }
}

} // namespace

std::vector<stream::Point> read_pcd(const std::string& path, std::int64_t stamp_ns) {
    require_file(path, "PCD scan");
    PcdCloud cloud;
    if (const char* error = pcd_module().read(path, cloud)) throw DatasetError(path + ": " + error);
    try {
        return bag::to_stream(bag::decode_points(cloud.data.data(), cloud.data.size(), cloud.height,
                                                 cloud.width, std::size_t(cloud.width) * cloud.point_step,
                                                 cloud.point_step, cloud.fields, stamp_ns));
    } catch (const std::invalid_argument& e) {
        throw DatasetError(path + ": " + e.what());
    }
}

void write_pcd(const std::string& path, std::span<const stream::Point> points) {
    std::string bytes;
    if (const char* error = pcd_module().encode_binary(points, bytes))
        throw DatasetError(path + ": " + error);
    try {
        stream::write_file(path, bytes);
    } catch (const std::system_error& e) {
        throw DatasetError(e.what());
    }
}

} // namespace slamfuse::datasets
