#pragma once
// The sensor descriptions in YAML calibration files: EuRoC's sensor.yaml (a camera's or the IMU's) and a
// Kalibr camchain's cameras. Each checks what it reads against the images; throws DatasetError naming the
// file and key.
#include "datasets/common/image_file.hpp"
#include "datasets/common/yaml_file.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <string>

namespace slamfuse::datasets {

/// EuRoC camN/sensor.yaml: rate_hz, T_BS (4x4, row-major), resolution (must match `shape`), camera_model,
/// intrinsics [fu, fv, cu, cv], distortion_model ("radial-tangential" is our "radtan"),
/// distortion_coefficients.
stream::SensorInfo euroc_camera_sensor(const std::string& yaml_path, std::uint16_t id,
                                       const std::string& name, const ImageShape& shape);
/// EuRoC imu0/sensor.yaml: rate_hz, T_BS and the four noise densities.
stream::SensorInfo euroc_imu_sensor(const std::string& yaml_path, std::uint16_t id, const std::string& name);

/// Camera `cam` (cam0, cam1) of a Kalibr camchain: intrinsics, distortion_model, distortion_coeffs,
/// resolution (must match `shape`), T_body_cam = T_cam_imu^-1.
stream::SensorInfo kalibr_camera_sensor(const YamlFile& camchain, const std::string& cam, std::uint16_t id,
                                        const ImageShape& shape);

} // namespace slamfuse::datasets
