// libFuzzer target: the calibration readers of the converters (lib/datasets/common/calibration_yaml.hpp,
// readers/kitti/calib.hpp): the input as an EuRoC camera and IMU sensor.yaml (images 752x480, as EuRoC's),
// as a Kalibr camchain's cam0 and cam1 (640x480, as UZH-FPV's), and as a KITTI calibration text file.
// Any input ends in a sensor description or a DatasetError; anything else is a finding.
#include "datasets/common/calibration_yaml.hpp"
#include "datasets/common/errors.hpp"
#include "datasets/common/matrices.hpp"
#include "datasets/readers/kitti/calib.hpp"
#include "memory_file.hpp"

using namespace slamfuse::datasets;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const slamfuse::fuzzing::MemoryFile file(data, size);
    if (!file.ok()) return 0;
    const auto expect_error = [](auto&& read) {
        try {
            read();
        } catch (const DatasetError&) {
        }
    };
    expect_error([&] { (void)euroc_camera_sensor(file.path(), 0, "cam0", {752, 480}); });
    expect_error([&] { (void)euroc_imu_sensor(file.path(), 2, "imu0"); });
    expect_error([&] {
        const YamlFile camchain(file.path());
        for (const char* cam : {"cam0", "cam1"})
            expect_error([&] { (void)kalibr_camera_sensor(camchain, cam, 0, {640, 480}); });
    });
    expect_error([&] {
        const KittiCalib calib = read_kitti_calib(file.path());
        for (const char* key : {"P0", "P1", "P2", "P3", "P_rect_00", "P_rect_01"})
            if (calib.has(key)) (void)projection(calib.get(key, 12));
        if (calib.has("R") && calib.has("T")) (void)calib.rigid();
        if (calib.has("R_rect_00")) (void)rigid_from_rows(calib.get("R_rect_00", 9).data());
        if (calib.has("Tr")) (void)from_rows_3x4(calib.get("Tr", 12).data());
    });
    return 0;
}
