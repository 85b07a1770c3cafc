# Two commands do everything on a fresh Debian 12 machine (as root):
#   make demo   install what is missing, build, plan on the bundled map, print where the outputs went
#   make test   install what is missing, build, run the whole CTest suite
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
CTEST_ARGS ?=
# Debian's python3 has numpy and matplotlib (scripts/debian-packages.txt); a pyenv python may not.
PYTHON ?= /usr/bin/python3

.PHONY: all deps configure build test test-asan test-tsan demo bench bench-closed-loop clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE long $(CTEST_ARGS)

# The whole suite (fast subset: no long/fuzz/install/bench labels) under ASan + UBSan (CMakePresets.json "asan").
test-asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS) --timeout 900

# The tests that run planners, the benchmark runner and the bridge in parallel threads, under
# ThreadSanitizer (CMakePresets.json "tsan"; not part of .ci/run: a third full build).
test-tsan: deps
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan -j $(JOBS)
	@ctest --preset tsan -j $(JOBS) --timeout 900

# Builds only what the demo runs (the CLI), not the tests, fuzzers and benchmarks of `make build`.
demo: configure
	@cmake --build $(BUILD_DIR) --target kinonav_cli -j $(JOBS)
	@bash scripts/demo.sh $(BUILD_DIR)

bench: build
	@cmake --build $(BUILD_DIR) --target bench_micro -j $(JOBS)
	@./$(BUILD_DIR)/bench_micro

# Closed loop on the real maps of ../shared/maps/ros (benchmarks/closed_loop.yaml, about 10-20 min):
# writes benchmarks/results/closed_loop.md and its pictures; runs go to out/closed_loop/.
# PLANNER_PARAMS="model=isotropic" (KEY=VALUE, space separated) is handed to every run's global planner.
PLANNER_PARAMS ?=
bench-closed-loop: configure
	@cmake --build $(BUILD_DIR) --target kinonav_cli -j $(JOBS)
	@$(PYTHON) benchmarks/closed_loop.py --build $(BUILD_DIR) $(foreach p,$(PLANNER_PARAMS),--planner-param $(p))

clean:
	@rm -rf $(BUILD_DIR) build-asan build-tsan
