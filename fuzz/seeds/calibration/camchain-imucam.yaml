cam0:
  T_cam_imu:
  - [-0.02822879, 0.01440125, 0.99949774, 0.00110212]
  - [-0.99960149, -0.00041887, -0.02822568, 0.02170142]
  - [0.00001218, -0.99989621, 0.01440734, -0.00005928]
  - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [-0.013721, 0.020727, -0.012786, 0.002485]
  distortion_model: equidistant
  intrinsics: [275.46, 274.99, 315.96, 242.79]
  resolution: [640, 480]
  rostopic: /snappy_cam/stereo_l
cam1:
  T_cam_imu:
  - [-0.01182306, 0.01155299, 0.99986336, -0.00029005]
  - [-0.99987014, 0.01081377, -0.01194809, -0.05790339]
  - [-0.01094988, -0.99987479, 0.01142361, -0.0001751]
  - [0.0, 0.0, 0.0, 1.0]
  camera_model: pinhole
  distortion_coeffs: [-0.009004, 0.010095, -0.007553, 0.001545]
  distortion_model: equidistant
  intrinsics: [277.22, 276.78, 314.61, 234.32]
  resolution: [640, 480]
  rostopic: /snappy_cam/stereo_r
