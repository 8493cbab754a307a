// libFuzzer target: the datasets' timestamped text files (lib/datasets/common/timed_files.hpp, stamps.hpp)
// as the converters read them: times files of seconds (KITTI times.txt), of dates (KITTI raw
// timestamps.txt) and of integer nanoseconds, checked to increase; and the IMU files of EuRoC and UZH-FPV.
// Any input ends in a DatasetError or in what the readers promise (stamps strictly increasing, IMU values
// finite numbers); anything else is a finding.
#include "datasets/common/timed_files.hpp"
#include "memory_file.hpp"

#include <cmath>

using namespace slamfuse::datasets;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const slamfuse::fuzzing::MemoryFile file(data, size);
    if (!file.ok()) return 0;
    for (StampParser parse : {parse_seconds_ns, parse_datetime_ns, parse_int_ns}) {
        try {
            require_increasing(read_stamp_lines(file.path(), parse), file.path());
        } catch (const DatasetError&) {
        }
    }
    for (const ImuColumns& layout : {kEurocImuColumns, kUzhFpvImuColumns}) {
        try {
            const ImuSamples imu = read_imu_file(file.path(), layout);
            if (imu.samples.size() != imu.stamps.size()) __builtin_trap();
            for (std::size_t i = 0; i < imu.samples.size(); ++i) {
                const auto& s = imu.samples[i];
                if (i > 0 && s.stamp_ns <= imu.samples[i - 1].stamp_ns) __builtin_trap();
                for (int k = 0; k < 3; ++k)
                    if (!std::isfinite(s.gyro[k]) || !std::isfinite(s.accel[k])) __builtin_trap();
            }
        } catch (const DatasetError&) {
        }
    }
    return 0;
}
