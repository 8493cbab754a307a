# lsd_slam_core without ROS: copied over upstream's rosbuild CMakeLists.txt (images/lsd-slam/Dockerfile).
# The library upstream builds (its lsd_SOURCE_FILES), less the parts that need ROS or a display:
# IOWrapper/ROS (ROS image stream and output), IOWrapper/OpenCV (the highgui display thread: the adapter
# links its own headless Util::displayImage / waitKey instead), LiveSLAMWrapper (the live node's driver)
# and the two mains. FabMap stays out as upstream's default has it (HAVE_FABMAP unset). g2o is ORB-SLAM2's
# Thirdparty copy (G2O_ROOT: its source tree, built), the 2014 API that LSD-SLAM was written against.
cmake_minimum_required(VERSION 3.25)
project(lsd_slam_core LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 11) # upstream's -std=c++0x
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(Boost 1.74 REQUIRED COMPONENTS thread system)
set(G2O_ROOT "" CACHE PATH "ORB-SLAM2's Thirdparty/g2o, built (lib/libg2o.so)")
find_library(G2O_LIBRARY g2o PATHS ${G2O_ROOT}/lib NO_DEFAULT_PATH REQUIRED)

set(src ${PROJECT_SOURCE_DIR}/src)
add_library(lsdslam SHARED
  ${src}/DataStructures/Frame.cpp ${src}/DataStructures/FramePoseStruct.cpp
  ${src}/DataStructures/FrameMemory.cpp ${src}/SlamSystem.cpp ${src}/DepthEstimation/DepthMap.cpp
  ${src}/DepthEstimation/DepthMapPixelHypothesis.cpp ${src}/util/globalFuncs.cpp ${src}/util/SophusUtil.cpp
  ${src}/util/settings.cpp ${src}/util/Undistorter.cpp ${src}/Tracking/Sim3Tracker.cpp
  ${src}/Tracking/Relocalizer.cpp ${src}/Tracking/SE3Tracker.cpp ${src}/Tracking/TrackingReference.cpp
  ${src}/IOWrapper/Timestamp.cpp ${src}/GlobalMapping/FabMap.cpp ${src}/GlobalMapping/KeyFrameGraph.cpp
  ${src}/GlobalMapping/g2oTypeSim3Sophus.cpp ${src}/GlobalMapping/TrackableKeyFrameSearch.cpp)
# Upstream's ENABLE_SSE code paths (SSE intrinsics in the trackers and the depth map) with -msse4.1 in
# place of -march=native: the image must run on any x86-64 with SSE 4.1.
target_compile_definitions(lsdslam PUBLIC ENABLE_SSE)
target_compile_options(lsdslam PUBLIC -msse4.1 PRIVATE -O3)
target_include_directories(lsdslam SYSTEM PUBLIC ${src} ${PROJECT_SOURCE_DIR}/thirdparty/Sophus ${G2O_ROOT})
target_link_libraries(lsdslam PUBLIC ${G2O_LIBRARY} ${OpenCV_LIBS} Boost::thread Boost::system Eigen3::Eigen)
