#include "datasets/common/calibration_yaml.hpp"

#include "datasets/common/errors.hpp"
#include "datasets/common/matrices.hpp"
#include "datasets/common/sensors.hpp"
#include "geometry/se3.hpp"

#include <sstream>

namespace slamfuse::datasets {

namespace {

stream::Pose T_BS(const YamlFile& y) {
    const auto m = y.numbers("T_BS.data");
    if (m.size() != 16)
        throw DatasetError(y.path() + ": T_BS.data has " + std::to_string(m.size()) +
                           " numbers, expected 16");
    return geometry::to_stream(from_rows_3x4(m.data()));
}

} // namespace

stream::SensorInfo euroc_camera_sensor(const std::string& yaml_path, std::uint16_t id,
                                       const std::string& name, const ImageShape& shape) {
    const YamlFile y(yaml_path);
    const double rate_hz = y.number("rate_hz");
    const stream::Pose T = T_BS(y);
    const auto res = y.numbers("resolution");
    if (res.size() != 2) throw DatasetError(y.path() + ": 'resolution' is not [width, height]");
    if (res[0] != shape.width || res[1] != shape.height) {
        std::ostringstream what; // doubles as written (an int cast of 1e30 is undefined)
        what << y.path() << ": resolution " << res[0] << "x" << res[1] << " does not match the images ("
             << shape.width << "x" << shape.height << ")";
        throw DatasetError(what.str());
    }
    const std::string camera_model = y.text("camera_model");
    const auto k = y.numbers("intrinsics");
    if (k.size() != 4) throw DatasetError(y.path() + ": 'intrinsics' is not [fu, fv, cu, cv]");
    const std::string distortion_model = y.text("distortion_model");
    return camera_sensor(
        {.id = id,
         .name = name,
         .shape = shape,
         .rate_hz = rate_hz,
         .T_body_sensor = T,
         .model = camera_model,
         .intrinsics = {k[0], k[1], k[2], k[3]},
         .distortion_model = distortion_model == "radial-tangential" ? "radtan" : distortion_model,
         .distortion = y.numbers("distortion_coefficients")});
}

stream::SensorInfo euroc_imu_sensor(const std::string& yaml_path, std::uint16_t id, const std::string& name) {
    const YamlFile y(yaml_path);
    const double rate_hz = y.number("rate_hz");
    const stream::Pose T = T_BS(y);
    return imu_sensor({.id = id,
                       .name = name,
                       .rate_hz = rate_hz,
                       .T_body_sensor = T,
                       .noise = {.gyro_noise = y.number("gyroscope_noise_density"),
                                 .gyro_random_walk = y.number("gyroscope_random_walk"),
                                 .accel_noise = y.number("accelerometer_noise_density"),
                                 .accel_random_walk = y.number("accelerometer_random_walk")}});
}

stream::SensorInfo kalibr_camera_sensor(const YamlFile& calib, const std::string& cam, std::uint16_t id,
                                        const ImageShape& shape) {
    const auto k = calib.numbers(cam + ".intrinsics");
    if (k.size() != 4)
        throw DatasetError(calib.path() + ": '" + cam + ".intrinsics' is not [fu, fv, cu, cv]");
    const std::string distortion_model = calib.text(cam + ".distortion_model");
    const std::vector<double> distortion = calib.numbers(cam + ".distortion_coeffs");
    const auto res = calib.numbers(cam + ".resolution");
    if (res.size() != 2 || res[0] != shape.width || res[1] != shape.height)
        throw DatasetError(calib.path() + ": '" + cam + ".resolution' does not match the images (" +
                           std::to_string(shape.width) + "x" + std::to_string(shape.height) + ")");
    const auto T = calib.numbers(cam + ".T_cam_imu");
    if (T.size() != 16) throw DatasetError(calib.path() + ": '" + cam + ".T_cam_imu' is not a 4x4 matrix");
    return camera_sensor({.id = id,
                          .name = cam,
                          .shape = shape,
                          .T_body_sensor = geometry::to_stream(from_rows_3x4(T.data()).inverse()),
                          .intrinsics = {k[0], k[1], k[2], k[3]},
                          .distortion_model = distortion_model,
                          .distortion = distortion});
}

} // namespace slamfuse::datasets
