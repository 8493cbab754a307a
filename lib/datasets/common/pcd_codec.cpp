// The module slamfuse-pcd.so: PCD files through PCL's pcl::PCDReader and pcl::PCDWriter (pcd_codec.hpp).
#include "datasets/common/pcd_codec.hpp"
#include "modules/modules.hpp"

#include <cstddef>
#include <cstring>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

namespace slamfuse::datasets {

namespace {

/// PCL prints its reasons on stderr; a tool prints one error line of its own instead.
void quiet_pcl() {
    static const bool done = [] {
        pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
        return true;
    }();
    (void)done;
}

const char* read(const std::string& path, PcdCloud& out) {
    quiet_pcl();
    pcl::PCDReader reader;
    pcl::PCLPointCloud2 cloud;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, data_type = 0;
    unsigned int data_at = 0;
    if (reader.readHeader(path, cloud, origin, orientation, version, data_type, data_at) < 0)
        return "not a PCD file PCL can read (a missing or malformed header line)";
    try {
        if (reader.read(path, cloud, origin, orientation, version) < 0)
            return "PCL cannot read its points (fewer than WIDTH x HEIGHT, or corrupt compressed data)";
    } catch (const std::exception&) { // pcl::PCLException, std::bad_alloc
        return "PCL cannot read its points (a malformed body)";
    }
    if (std::size_t(cloud.row_step) * cloud.height != cloud.data.size() ||
        std::size_t(cloud.point_step) * cloud.width != cloud.row_step)
        return "PCL read a cloud whose size does not match its WIDTH, HEIGHT and fields";
    out.width = cloud.width;
    out.height = cloud.height;
    out.point_step = cloud.point_step;
    out.fields.clear();
    for (const pcl::PCLPointField& f : cloud.fields)
        out.fields.push_back({f.name, f.offset, f.datatype});
    out.data = std::move(cloud.data);
    return nullptr;
}

/// One stream::Point's bytes as PCL fields; flags (the last 2 bytes) stay out (PCL pads them as "_").
pcl::PCLPointField field(const char* name, std::uint32_t offset, std::uint8_t datatype) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = datatype;
    f.count = 1;
    return f;
}

const char* encode_binary(std::span<const stream::Point> points, std::string& bytes) {
    pcl::PCLPointCloud2 cloud;
    cloud.width = static_cast<std::uint32_t>(points.size());
    cloud.height = 1;
    cloud.is_dense = true;
    cloud.point_step = sizeof(stream::Point);
    cloud.row_step = cloud.point_step * cloud.width;
    using P = stream::Point;
    cloud.fields = {field("x", offsetof(P, x), pcl::PCLPointField::FLOAT32),
                    field("y", offsetof(P, y), pcl::PCLPointField::FLOAT32),
                    field("z", offsetof(P, z), pcl::PCLPointField::FLOAT32),
                    field("intensity", offsetof(P, intensity), pcl::PCLPointField::FLOAT32),
                    field("time", offsetof(P, time), pcl::PCLPointField::FLOAT32),
                    field("ring", offsetof(P, ring), pcl::PCLPointField::UINT16)};
    const std::string header =
        pcl::PCDWriter().generateHeaderBinary(cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity());
    if (header.empty()) return "PCL cannot make the PCD header";
    bytes.assign(header + "DATA binary\n"); // as pcl::PCDWriter::writeBinary writes it
    bytes.append(reinterpret_cast<const char*>(points.data()), points.size_bytes());
    return nullptr;
}

const PcdModule kModule{read, encode_binary};

} // namespace

} // namespace slamfuse::datasets

SLAMFUSE_MODULE(slamfuse::datasets::kModule)
