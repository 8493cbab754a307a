// libFuzzer target: any bytes, on either reader path, end in records or a StreamError, never a crash,
// and never an allocation beyond the payload cap. Every record returned is decoded as its type.
#include "memory_file.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <unistd.h>

using namespace slamfuse::stream;

namespace {

void decode_as_type(const Record& r) {
    switch (r.type()) {
    case RecordType::StreamInfo:
        (void)decode<StreamInfo>(r);
        break;
    case RecordType::SensorInfo:
        (void)decode<SensorInfo>(r);
        break;
    case RecordType::Image:
    case RecordType::Depth: {
        const Image img = decode<Image>(r);
        volatile std::uint8_t last = img.data_size() ? img.data[img.data_size() - 1] : 0; // in bounds
        (void)last;
        break;
    }
    case RecordType::PointCloud: {
        const auto c = decode<PointCloud>(r);
        volatile float x = c.points.empty() ? 0.f : c.points.back().x;
        (void)x;
        break;
    }
    case RecordType::Imu:
        (void)decode<ImuBatch>(r);
        break;
    case RecordType::GroundTruthPose:
    case RecordType::EstimatedPose:
        (void)decode<PoseRecord>(r);
        break;
    case RecordType::Perturbation:
        (void)decode<Perturbation>(r);
        break;
    case RecordType::Timing:
        (void)decode<Timing>(r);
        break;
    case RecordType::Event:
        (void)decode<Event>(r);
        break;
    case RecordType::Metric:
        (void)decode<Metric>(r);
        break;
    case RecordType::Provenance:
        (void)decode<Provenance>(r);
        break;
    default:
        break;
    }
}

void read_all(int fd, bool mmap_path) {
    ReaderOptions options;
    options.allow_mmap = mmap_path;
    options.verify_payload_crc = true;
    options.max_payload = 1 << 20;
    options.block_size = 256; // small blocks: records straddle reads, and each run stays cheap
    try {
        Reader reader(fd, options);
        while (const Record* r = reader.next()) {
            try {
                decode_as_type(*r);
            } catch (const StreamError&) {
            }
        }
    } catch (const StreamError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A memory file serves both paths: mapped as a regular file, or read block by block.
    const slamfuse::fuzzing::MemoryFile file(data, size);
    if (!file.ok()) return 0;
    for (bool mapped : {true, false}) {
        ::lseek(file.fd(), 0, SEEK_SET);
        read_all(file.fd(), mapped);
    }
    return 0;
}
