// The module slamfuse-pcd.so: PCD files through PCL's pcl::PCDReader and pcl::PCDWriter (pcd_codec.hpp).
#include "datasets/common/pcd_codec.hpp"
#include "modules/modules.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <sys/mman.h>
#include <unistd.h>

namespace slamfuse::datasets {

namespace {

/// PCL says why it cannot read a file only on stderr (pcl::console), and some faults (a cut ASCII line)
/// only as a warning while it returns success. Its messages go to an in-memory file while it reads, so that
/// the tool prints one error line with PCL's reason instead. slam-convert reads on one thread.
class PclMessages {
  public:
    PclMessages() {
        std::fflush(stderr);
        memory_ = ::memfd_create("pcl-messages", MFD_CLOEXEC);
        saved_ = ::dup(STDERR_FILENO);
        if (memory_ >= 0 && saved_ >= 0) ::dup2(memory_, STDERR_FILENO);
    }
    ~PclMessages() { restore(); }
    /// Ends the capture; the first message of a function other than readHeader (whose warnings are the
    /// defaults it took), without its "[pcl::...] " prefix, or "" when there was none.
    std::string reason() {
        restore();
        std::string text(4096, '\0');
        const ssize_t got = memory_ >= 0 ? ::pread(memory_, text.data(), text.size(), 0) : -1;
        text.resize(got > 0 ? std::size_t(got) : 0);
        for (std::size_t at = 0; at < text.size();) {
            const std::size_t end = std::min(text.find('\n', at), text.size());
            std::string line = text.substr(at, end - at);
            at = end + 1;
            if (line.find("::readHeader]") != std::string::npos) continue;
            if (const auto close = line.find("] ");
                line.rfind("[pcl::", 0) == 0 && close != std::string::npos)
                line = line.substr(close + 2);
            if (!line.empty()) return "PCL: " + line;
        }
        return "";
    }

  private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(stderr);
        ::dup2(saved_, STDERR_FILENO);
        ::close(saved_);
        saved_ = -1;
    }
    int memory_ = -1, saved_ = -1;
};

/// PCL prints no colour codes or info lines into the capture: warnings and errors only.
void set_pcl_verbosity() {
    static const bool done = [] {
        pcl::console::setVerbosityLevel(pcl::console::L_WARN);
        return true;
    }();
    (void)done;
}

/// The message kept in the caller's cloud (no thread_local here: LeakSanitizer's exit scan crashes on a
/// dlopen()ed module's TLS, as in stream/image_codec.cpp).
const char* fail(PcdCloud& out, std::string why) {
    out.failure = std::move(why);
    return out.failure.c_str();
}

const char* read(const std::string& path, PcdCloud& out) {
    set_pcl_verbosity();
    pcl::PCDReader reader;
    pcl::PCLPointCloud2 cloud;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, data_type = 0;
    unsigned int data_at = 0;
    PclMessages messages;
    if (reader.readHeader(path, cloud, origin, orientation, version, data_type, data_at) < 0) {
        const std::string why = messages.reason();
        return fail(out, why.empty() ? "not a PCD file PCL can read (its header)" : why);
    }
    // PCL's read() dereferences the first field: a header without FIELDS (any text file) would crash it.
    if (cloud.fields.empty()) return "not a PCD file (no FIELDS line)";
    if (std::size_t(cloud.width) * cloud.height > 0) {
        int result = -1;
        try {
            result = reader.read(path, cloud, origin, orientation, version);
        } catch (const std::exception& e) { // pcl::PCLException, std::bad_alloc
            return fail(out, std::string("PCL: ") + e.what());
        }
        const std::string why = messages.reason();
        if (result < 0 || !why.empty()) return fail(out, why.empty() ? "PCL cannot read its points" : why);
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
