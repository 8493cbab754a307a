# F-LOAM (wh200720041/floam 76e9b02, BSD-style licence) with slamfuse's adapter, on Debian 12 (PCL 1.13,
# Ceres 2.1). Built by scripts/docker/build-upstream.sh (make image-floam), which puts the pinned archive in
# upstream/ (sha256 checked) and the adapter package's sources in slamfuse/. Nothing is downloaded at run time.
FROM debian:bookworm
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make patch libpcl-dev libceres-dev libeigen3-dev nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
COPY upstream/ upstream/
COPY patches/ patches/
RUN tar xzf upstream/floam-76e9b02.tar.gz \
    && for p in patches/*.patch; do patch -d floam-76e9b02 -p1 < "$p"; done
COPY common/ common/
COPY adapter/ adapter/
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
      -DFLOAM_SOURCE=/src/floam-76e9b02 \
    && cmake --build adapter-build -j"$(nproc)" \
    && install -m 755 adapter-build/floam-adapter /usr/local/bin/slam-adapter \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
