# A-LOAM (HKUST-Aerial-Robotics/A-LOAM e51f88c, BSD-style licence) with slamfuse's adapter, on Debian 12
# (PCL 1.13, Ceres 2.1, Debian's ROS 1 message and time headers; no ROS master: the nodes run on slamfuse's
# in-process ROS stand-in). Built by scripts/docker/build-upstream.sh (make image-aloam), which puts the
# pinned archive in upstream/ (sha256 checked), the adapter package's sources in slamfuse/ and the stand-in
# in common/ros-standin/ (named in ./common.list). Nothing is downloaded at run time.
FROM debian:bookworm
# The first three steps are images/floam's, word for word: the daemon reuses those layers (PCL, Ceres and
# the adapter package, most of the build time) when slamfuse/floam is built.
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make patch libpcl-dev libceres-dev libeigen3-dev nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
RUN apt-get update && apt-get install -y --no-install-recommends \
      libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libpcl-conversions-dev libtf-dev \
    && rm -rf /var/lib/apt/lists/*
COPY upstream/ upstream/
COPY patches/ patches/
RUN tar xzf upstream/a-loam-e51f88c.tar.gz \
    && for p in patches/*.patch; do patch -d a-loam-e51f88c -p1 < "$p"; done
COPY common/ common/
COPY adapter/ adapter/
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
      -DALOAM_SOURCE=/src/a-loam-e51f88c -DROS_STANDIN_SOURCE=/src/common/ros-standin \
      -DCMAKE_INSTALL_PREFIX=/usr/local \
    && cmake --build adapter-build -j"$(nproc)" && adapter-build/ros-standin/ros_standin_test \
    && cmake --install adapter-build > /dev/null \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
