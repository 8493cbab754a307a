# ORB-SLAM2 (raulmur/ORB_SLAM2 f2e6f51, GPLv3; its bundled DBoW2 and g2o) with Pangolin 0.9.5 and
# slamfuse's adapter, on Debian 12 (OpenCV 4.6, Eigen 3.4, GCC 12). Built by scripts/docker/build-upstream.sh
# (make image-orb-slam2): upstream/ holds the pinned archives (sha256 checked), slamfuse/ the adapter
# package's sources, training/ the vocabulary's training images and vocabulary/ a vocabulary file given by
# the user (images/orb-slam2/context.sh). Layers: apt, Pangolin, ORB-SLAM2, the vocabulary, then the parts
# that change (slamfuse's adapter package, the adapter). Nothing is downloaded at run time.
FROM debian:bookworm
RUN apt-get update && apt-get install -y --no-install-recommends \
      g++ cmake make patch pkg-config libopencv-dev libeigen3-dev libepoxy-dev libgl-dev libegl-dev \
      nlohmann-json3-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# Pangolin: only its libraries (ORB-SLAM2's viewer code links against them; the adapter runs no viewer),
# with GLVND's libOpenGL that its CMake asks for.
COPY upstream/pangolin-2e86fc0.tar.gz upstream/
RUN apt-get update && apt-get install -y --no-install-recommends libopengl-dev \
    && rm -rf /var/lib/apt/lists/* \
    && tar xzf upstream/pangolin-2e86fc0.tar.gz \
    && cmake -S pangolin-2e86fc0 -B pangolin-build -DCMAKE_BUILD_TYPE=Release -DBUILD_EXAMPLES=OFF \
      -DBUILD_TOOLS=OFF -DBUILD_PANGOLIN_PYTHON=OFF > /dev/null \
    && cmake --build pangolin-build -j"$(nproc)" && cmake --install pangolin-build > /dev/null \
    && ldconfig && rm -rf pangolin-*
# ORB-SLAM2 in /opt/orb-slam2 (its CMake puts the libraries in lib/ of the source tree), patched: patches/;
# make -k: a failing build logs every compile error at once.
COPY upstream/orb-slam2-f2e6f51.tar.gz upstream/
COPY patches/ patches/
RUN tar xzf upstream/orb-slam2-f2e6f51.tar.gz && mv orb-slam2-f2e6f51 /opt/orb-slam2 \
    && for p in patches/*.patch; do patch -s -d /opt/orb-slam2 -p1 < "$p"; done \
    && cd /opt/orb-slam2 \
    && cmake -S Thirdparty/DBoW2 -B Thirdparty/DBoW2/build -DCMAKE_BUILD_TYPE=Release > /dev/null \
    && cmake --build Thirdparty/DBoW2/build -j"$(nproc)" \
    && cmake -S Thirdparty/g2o -B Thirdparty/g2o/build -DCMAKE_BUILD_TYPE=Release > /dev/null \
    && cmake --build Thirdparty/g2o/build -j"$(nproc)" && rm -rf Thirdparty/*/build
RUN cd /opt/orb-slam2 && cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null \
    && cmake --build build --target ORB_SLAM2 -j"$(nproc)" -- -k && rm -rf build
ENV LD_LIBRARY_PATH=/opt/orb-slam2/lib:/opt/orb-slam2/Thirdparty/DBoW2/lib:/opt/orb-slam2/Thirdparty/g2o/lib
# The vocabulary: vocabulary/ORBvoc.txt when the build was given one (ORB_VOCABULARY, context.sh), else
# one trained here on training/ by vocabulary/train_vocabulary.cpp (k 10, L 6 as upstream: its BoW matching
# indexes features 4 levels above the leaves; README: not upstream's vocabulary).
COPY vocabulary/ vocabulary/
COPY training/ training/
RUN cmake -S vocabulary -B vocabulary-build -DCMAKE_BUILD_TYPE=Release > /dev/null \
    && cmake --build vocabulary-build -j"$(nproc)" \
    && install -m 755 vocabulary-build/train-vocabulary /usr/local/bin/orb-slam2-train-vocabulary \
    && mkdir -p /opt/orb-slam2/Vocabulary \
    && if [ -f vocabulary/ORBvoc.txt ]; then \
         cp vocabulary/ORBvoc.txt /opt/orb-slam2/Vocabulary/ORBvoc.txt \
         && echo "given to the image build (ORB_VOCABULARY)" > /opt/orb-slam2/Vocabulary/ORIGIN; \
       else \
         orb-slam2-train-vocabulary /opt/orb-slam2/Vocabulary/ORBvoc.txt 10 6 training/*.png \
           2> /opt/orb-slam2/Vocabulary/ORIGIN \
         && cat /opt/orb-slam2/Vocabulary/ORIGIN; \
       fi \
    && rm -rf vocabulary-build training
COPY slamfuse/ slamfuse/
RUN cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX=/opt/slamfuse > /dev/null \
    && cmake --build slamfuse-build -j"$(nproc)" && cmake --install slamfuse-build > /dev/null
COPY adapter/ adapter/
RUN cmake -S adapter -B adapter-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
    && cmake --build adapter-build -j"$(nproc)" \
    && install -m 755 adapter-build/orb-slam2-adapter /usr/local/bin/slam-adapter \
    && rm -rf /src/*-build
RUN useradd --create-home --uid 1000 slam
USER slam
CMD ["slam-adapter", "--idle"]
