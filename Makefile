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

# Debian 12 packages the project needs: one list per concern in scripts/packages/*.txt ('#' comments).
DEB_PACKAGES := $(shell sed -e 's/\#.*//' scripts/packages/*.txt | sort -u)

.PHONY: all build deps test test-docker demo sanitize fuzz bench format clean

all: build

# Installs only what is missing; apt-get update runs once, and only when something is missing.
deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  if [ "$$(id -u)" != 0 ]; then echo "make deps: run as root (or with sudo) to install packages" >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "all packages present"; fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_ARGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

# Runs through a real Docker engine: a private dockerd, an image built with no registry, slam-run
# --image and --container against the in-process run (scripts/docker/test.sh).
test-docker: build
	scripts/docker/test.sh $(BUILD)

# The tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer (optimised, -O2 -g:
# at -O0 the LiDAR tests alone take over ten minutes; warnings are the plain build's job, since GCC warns
# spuriously under sanitizers).
sanitize:
	$(MAKE) test BUILD=build-sanitize CTEST_ARGS="$(CTEST_ARGS)" CMAKE_ARGS="$(CMAKE_ARGS) -DSLAMFUSE_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLAMFUSE_WERROR=OFF"

# libFuzzer on every parser of outside input (fuzz/, docs/benchmarks.md "Fuzzing"): FUZZ_SECONDS in all,
# shared evenly by the targets; it fails when a target finds a crash. fuzz-campaign: FUZZ_CAMPAIGN_SECONDS
# per target, figures in bench/results/fuzz-campaign.json. Corpora are kept in build-fuzz/corpus/; the
# seeds come from the real files in ../shared and examples/ (and stream-fixture's streams for the reader).
FUZZ_SECONDS ?= 60
FUZZ_CAMPAIGN_SECONDS ?= 300
FUZZ_FOLDERS := stream;errors;geometry;fuzz;datasets;algorithm;run
.PHONY: fuzz-build fuzz-campaign
fuzz-build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target stream-fixture
	cmake -S . -B build-fuzz -DSLAMFUSE_FUZZ=ON "-DSLAMFUSE_ONLY=$(FUZZ_FOLDERS)" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build build-fuzz -j $(JOBS) --target fuzz_targets
fuzz: fuzz-build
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

demo: build
	scripts/demo.sh $(BUILD)

# Perturbation sweeps: sweep-demo, sweep-report (docs/sweeps.md).
include scripts/sweep-targets.mk

format:
	find lib tools tests bench fuzz -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
