# LeGO-LOAM (RobustFieldAutonomyLab/LeGO-LOAM 896a7a9, BSD-3-Clause) on GTSAM 4.2.0 (borglab/gtsam 4f66a49,
# BSD) with slamfuse's adapter, on Debian 12 (PCL 1.13, Boost 1.74, OpenCV 4.6 core, Debian's ROS 1 message
# and time headers; no ROS master: the four nodes run on slamfuse's in-process ROS stand-in). Built by
# scripts/docker/build-upstream.sh (make image-lego-loam), which puts the pinned archives in upstream/
# (sha256 checked), the adapter package's sources in slamfuse/ and the stand-in in common/ros-standin/
# (named in ./common.list). Nothing is downloaded at run time.
FROM debian:bookworm
# The first step is images/floam's and images/aloam's, word for word (the daemon reuses that layer).
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make patch libpcl-dev libceres-dev libeigen3-dev nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# GTSAM 4.2.0, the library only, in layers of its own before anything of slamfuse's: edits to the adapter
# package or to this recipe's adapter do not rebuild it. No TBB (one thread: lock step, deterministic),
# Debian's Eigen 3.4, no -march=native.
RUN apt-get update && apt-get install -y --no-install-recommends \
      libboost-serialization-dev libboost-system-dev libboost-filesystem-dev libboost-thread-dev \
      libboost-program-options-dev libboost-date-time-dev libboost-timer-dev libboost-chrono-dev \
      libboost-regex-dev \
    && rm -rf /var/lib/apt/lists/*
COPY upstream/gtsam-4f66a49.tar.gz upstream/
RUN tar xzf upstream/gtsam-4f66a49.tar.gz \
    && cmake -S gtsam-4f66a49 -B gtsam-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr/local \
      -DGTSAM_USE_SYSTEM_EIGEN=ON -DGTSAM_BUILD_WITH_MARCH_NATIVE=OFF -DGTSAM_WITH_TBB=OFF \
      -DGTSAM_BUILD_TESTS=OFF -DGTSAM_BUILD_EXAMPLES_ALWAYS=OFF -DGTSAM_BUILD_TIMING_ALWAYS=OFF \
      -DGTSAM_BUILD_UNSTABLE=OFF -DGTSAM_BUILD_PYTHON=OFF -DGTSAM_UNSTABLE_BUILD_PYTHON=OFF \
      -DGTSAM_INSTALL_MATLAB_TOOLBOX=OFF -DGTSAM_INSTALL_CPPUNITLITE=OFF -DGTSAM_BUILD_WITH_CCACHE=OFF -DGTSAM_BUILD_DOCS=OFF \
      > /dev/null \
    && cmake --build gtsam-build -j2 && cmake --install gtsam-build > /dev/null && ldconfig \
    && rm -rf gtsam-4f66a49 gtsam-build upstream
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
# images/aloam's ROS packages, OpenCV's core (LeGO's cv::Mat and solvers) and Debian's gencpp with the
# std_msgs definitions (cloud_msgs/cloud_info.h is generated from upstream's .msg in the adapter's build).
RUN apt-get update && apt-get install -y --no-install-recommends \
      libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libpcl-conversions-dev libtf-dev \
      libopencv-core-dev python3-gencpp python3-genmsg ros-std-msgs \
    && rm -rf /var/lib/apt/lists/*
COPY upstream/lego-loam-896a7a9.tar.gz upstream/
COPY patches/ patches/
RUN tar xzf upstream/lego-loam-896a7a9.tar.gz \
    && for p in patches/*.patch; do patch -d lego-loam-896a7a9 -p1 < "$p"; done
COPY common/ common/
COPY adapter/ adapter/
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
      -DLEGO_SOURCE=/src/lego-loam-896a7a9 -DROS_STANDIN_SOURCE=/src/common/ros-standin \
      -DCMAKE_INSTALL_PREFIX=/usr/local \
    && cmake --build adapter-build -j"$(nproc)" && adapter-build/ros-standin/ros_standin_test \
    && cmake --install adapter-build > /dev/null \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
