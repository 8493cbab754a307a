# slamfuse: top-level entry points. The build itself is CMake; this file only drives it.
BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
CTEST_ARGS ?=
export SLAM_DATA ?= $(abspath ../shared/data)
# ccache: share hits between checkouts of the same tree (paths relative to the checkout).
export CCACHE_BASEDIR ?= $(CURDIR)
export CCACHE_NOHASHDIR ?= 1
# In CI (CI=true) warnings are errors.
ifeq ($(CI),true)
CMAKE_ARGS += -DSLAMFUSE_WERROR=ON
endif

# Debian 12 packages by purpose: scripts/packages/PURPOSE.txt ('#' comments), installed by scripts/deps.sh
# (only those missing). Each entry point installs just what it needs; `make deps` installs them all.
DEPS_DEMO := build demo
DEPS_TEST := $(DEPS_DEMO) tests browser slurm
DEPS_ALL  := $(DEPS_TEST) docker fuzz
# The tools `make demo` runs (it builds only these).
DEMO_TOOLS := slam-convert slam-fuzz slam-run slam-eval slam-diagnose

# One progress line per step: minutes:seconds since this make began, so a newcomer sees where time goes.
ifndef SLAMFUSE_T0
SLAMFUSE_T0 := $(shell date +%s)
endif
export SLAMFUSE_T0
STEP = @t=$$(( $$(date +%s) - $(SLAMFUSE_T0) )); printf '==> [%02d:%02d] %s\n' $$((t / 60)) $$((t % 60))

.PHONY: deps deps-build deps-demo deps-test deps-docker deps-fuzz configure build-demo-tools
deps:
	$(STEP) "packages: $(DEPS_ALL)"
	@scripts/deps.sh $(DEPS_ALL)
deps-build:
	$(STEP) "packages: build"
	@scripts/deps.sh build
deps-demo:
	$(STEP) "packages: $(DEPS_DEMO)"
	@scripts/deps.sh $(DEPS_DEMO)
deps-test:
	$(STEP) "packages: $(DEPS_TEST)"
	@scripts/deps.sh $(DEPS_TEST)
deps-docker:
	$(STEP) "packages: docker"
	@scripts/deps.sh docker
deps-fuzz:
	$(STEP) "packages: fuzz"
	@scripts/deps.sh fuzz

$(BUILD)/CMakeCache.txt:
	$(STEP) "configure $(BUILD)/"
	cmake -S . -B $(BUILD) $(CMAKE_ARGS)

configure: deps-build $(BUILD)/CMakeCache.txt

build: configure
	$(STEP) "build everything (tools, libraries, tests) with $(JOBS) jobs"
	cmake --build $(BUILD) -j $(JOBS)

build-demo-tools: configure
	$(STEP) "build the demo's tools: $(DEMO_TOOLS)"
	cmake --build $(BUILD) -j $(JOBS) --target $(DEMO_TOOLS)

test: deps-test build
	$(STEP) "run the tests (ctest -j $(JOBS))"
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)
	$(STEP) "tests done"

# Runs through a real Docker engine: a private dockerd, an image built with no registry, slam-run
# --image and --container against the in-process run (scripts/docker/test.sh).
test-docker: deps-docker build
	$(STEP) "real-container tests (scripts/docker/test.sh)"
	scripts/docker/test.sh $(BUILD)

# Third-party systems in their own images (images/NAME/, docs/upstream.md): `make images` builds them all,
# `make image-NAME` one, as slamfuse/NAME:COMMIT7 and :latest. The daemon: $$DOCKER_HOST, else the system's,
# else a private one whose state persists under $(BUILD)/docker (`make docker-host` prints it, `make
# docker-stop` stops it). test-upstream runs the CI systems through slam-run --image; test-upstream-all all
# (orb-slam2 only there: its image takes about 24 min from scratch here, images/orb-slam2/README.md).
UPSTREAM_IMAGES := $(patsubst images/%/Dockerfile,%,$(wildcard images/*/Dockerfile))
UPSTREAM_CI     := kiss-icp floam aloam
.PHONY: images docker-host docker-stop test-upstream test-upstream-all $(addprefix image-,$(UPSTREAM_IMAGES))
images: $(addprefix image-,$(UPSTREAM_IMAGES))
$(addprefix image-,$(UPSTREAM_IMAGES)): image-%: deps-docker
	$(STEP) "image slamfuse/$*"
	scripts/docker/build-upstream.sh $*
docker-host:
	@scripts/docker/host.sh $(BUILD)/docker
docker-stop:
	scripts/docker/dockerd-stop.sh $(BUILD)/docker
test-upstream: build $(addprefix image-,$(UPSTREAM_CI))
	$(STEP) "upstream systems in their images: $(UPSTREAM_CI)"
	scripts/docker/test-upstream.sh $(BUILD) $(UPSTREAM_CI)
test-upstream-all: build images
	scripts/docker/test-upstream.sh $(BUILD) $(UPSTREAM_IMAGES)

# The tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer (optimised, -O2 -g:
# at -O0 the LiDAR tests alone take over ten minutes; warnings are the plain build's job, since GCC warns
# spuriously under sanitizers).
sanitize:
	$(MAKE) test BUILD=build-sanitize CMAKE_ARGS="$(CMAKE_ARGS) -DSLAMFUSE_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLAMFUSE_WERROR=OFF"

# libFuzzer on every parser of outside input (fuzz/, docs/benchmarks.md "Fuzzing"): FUZZ_SECONDS in all,
# shared evenly by the targets; it fails when a target finds a crash. fuzz-campaign: FUZZ_CAMPAIGN_SECONDS
# per target, figures in bench/results/fuzz-campaign.json. Corpora are kept in build-fuzz/corpus/; the
# seeds come from the real files in ../shared and examples/ (and stream-fixture's streams for the reader).
FUZZ_SECONDS ?= 60
FUZZ_CAMPAIGN_SECONDS ?= 300
FUZZ_FOLDERS := stream;errors;geometry;fuzz;datasets;algorithm;run
.PHONY: fuzz-build fuzz-campaign
fuzz-build: deps-fuzz configure
	$(STEP) "libFuzzer targets: build"
	cmake --build $(BUILD) -j $(JOBS) --target stream-fixture
	cmake -S . -B build-fuzz -DSLAMFUSE_FUZZ=ON "-DSLAMFUSE_ONLY=$(FUZZ_FOLDERS)" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build build-fuzz -j $(JOBS) --target fuzz_targets
fuzz: fuzz-build
	$(STEP) "libFuzzer targets, $(FUZZ_SECONDS) s in all"
	scripts/run-fuzz.sh build-fuzz $(FUZZ_SECONDS)
fuzz-campaign: fuzz-build
	scripts/run-fuzz.sh build-fuzz $(FUZZ_CAMPAIGN_SECONDS) --campaign bench/results/fuzz-campaign.json

# Every scripts/bench-NAME.sh is a benchmark: `make bench-NAME` runs one, `make bench` all.
# Each writes bench/results/NAME.json and prints a table.
BENCHES := $(patsubst scripts/bench-%.sh,bench-%,$(wildcard scripts/bench-*.sh))
.PHONY: $(BENCHES)
bench: $(BENCHES)
$(BENCHES): bench-%: build
	scripts/bench-$*.sh $(BUILD)

demo: deps-demo build-demo-tools
	$(STEP) "run the demo (scripts/demo.sh)"
	scripts/demo.sh $(BUILD)
	$(STEP) "demo done"

# Perturbation sweeps: sweep-demo, sweep-report (docs/sweeps.md).
include scripts/sweep-targets.mk

format:
	find lib tools tests bench fuzz -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
