# LSD-SLAM (tum-vision/lsd_slam d1e6f0e, GPLv3: lsd_slam_core without ROS) with g2o from ORB-SLAM2's
# Thirdparty (raulmur/ORB_SLAM2 f2e6f51) and slamfuse's adapter, on Debian 12 (OpenCV 4.6, Eigen 3.4,
# Boost 1.74, GCC 12). Built by scripts/docker/build-upstream.sh (make image-lsd-slam): upstream/ holds the
# pinned archives (sha256 checked), slamfuse/ the adapter package's sources. Layers: apt (the first the
# very line of images/orb-slam2, so the daemon shares it), g2o, lsd_slam_core, then the parts that change
# (slamfuse's adapter package, the adapter). Nothing is downloaded at run time.
FROM debian:bookworm
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make patch pkg-config libopencv-dev libeigen3-dev libepoxy-dev libgl-dev libegl-dev \
      nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
RUN apt-get update && apt-get install -y --no-install-recommends libboost-thread-dev libboost-system-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# g2o: ORB-SLAM2's Thirdparty/g2o only (one libg2o.so: core, stuff, the Eigen and dense solvers, the sba
# and sim3 types), in /opt/g2o, the include root of <g2o/...>.
COPY upstream/orb-slam2-f2e6f51.tar.gz upstream/
COPY patches/g2o/ patches/g2o/
RUN tar xzf upstream/orb-slam2-f2e6f51.tar.gz orb-slam2-f2e6f51/Thirdparty/g2o \
    && mv orb-slam2-f2e6f51/Thirdparty/g2o /opt/g2o && rm -rf orb-slam2-f2e6f51 \
    && for p in patches/g2o/*.patch; do patch -s -d /opt/g2o -p1 < "$p"; done \
    && cmake -S /opt/g2o -B g2o-build -DCMAKE_BUILD_TYPE=Release > /dev/null \
    && cmake --build g2o-build -j"$(nproc)" && rm -rf g2o-build
# lsd_slam_core in /opt/lsd-slam, patched (patches/lsd-slam/), built by core/CMakeLists.txt (no ROS)
# into lib/liblsdslam.so; make -k: a failing build logs every compile error at once.
COPY upstream/lsd-slam-d1e6f0e.tar.gz upstream/
COPY patches/lsd-slam/ patches/lsd-slam/
COPY core/ core/
RUN tar xzf upstream/lsd-slam-d1e6f0e.tar.gz lsd-slam-d1e6f0e/lsd_slam_core lsd-slam-d1e6f0e/LICENSE \
    && mv lsd-slam-d1e6f0e/lsd_slam_core /opt/lsd-slam && mv lsd-slam-d1e6f0e/LICENSE /opt/lsd-slam/ \
    && rm -rf lsd-slam-d1e6f0e \
    && for p in patches/lsd-slam/*.patch; do patch -s -d /opt/lsd-slam -p1 < "$p"; done \
    && cp core/CMakeLists.txt /opt/lsd-slam/CMakeLists.txt \
    && cmake -S /opt/lsd-slam -B lsd-build -DCMAKE_BUILD_TYPE=Release -DG2O_ROOT=/opt/g2o > /dev/null \
    && cmake --build lsd-build -j"$(nproc)" -- -k \
    && mkdir -p /opt/lsd-slam/lib && cp lsd-build/liblsdslam.so /opt/lsd-slam/lib/ && rm -rf lsd-build
ENV LD_LIBRARY_PATH=/opt/lsd-slam/lib:/opt/g2o/lib
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
COPY adapter/ adapter/
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
    && cmake --build adapter-build -j"$(nproc)" \
    && install -m 755 adapter-build/lsd-slam-adapter /usr/local/bin/slam-adapter \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
