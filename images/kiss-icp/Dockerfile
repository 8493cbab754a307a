# KISS-ICP (PRBonn/kiss-icp 4bd9a10, MIT) with slamfuse's adapter, on Debian 12. Built by
# scripts/docker/build-upstream.sh (make image-kiss-icp), which puts the pinned archives in upstream/ (their
# sha256 checked) and the adapter package's sources in slamfuse/. Nothing is downloaded at run time.
FROM debian:bookworm
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make libeigen3-dev libtbb-dev robin-map-dev nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY upstream/ upstream/
RUN tar xzf upstream/sophus-d0b7315.tar.gz && tar xzf upstream/kiss-icp-4bd9a10.tar.gz
# Sophus 1.24.6 is header-only: installed, not built.
RUN cmake -S sophus-d0b7315 -B sophus-build -DBUILD_SOPHUS_TESTS=OFF -DBUILD_SOPHUS_EXAMPLES=OFF \
      -DCMAKE_BUILD_TYPE=Release > /dev/null && cmake --install sophus-build > /dev/null
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
COPY adapter/ adapter/
# Release as upstream sets it (-O3), no -march=native (upstream sets none either).
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
      -DKISS_ICP_SOURCE=/src/kiss-icp-4bd9a10/cpp/kiss_icp -DUSE_CCACHE=OFF \
    && cmake --build adapter-build -j"$(nproc)" \
    && install -m 755 adapter-build/kiss-icp-adapter /usr/local/bin/slam-adapter \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
