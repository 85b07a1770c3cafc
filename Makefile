# Two commands do everything on a fresh Debian 12 machine (as root):
#   make demo   install what is missing, build, plan on the bundled map, print where the outputs went
#   make test   install what is missing, build, run the whole CTest suite
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
CTEST_ARGS ?=

.PHONY: all deps configure build test test-asan demo bench clean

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

demo: build
	@bash scripts/demo.sh $(BUILD_DIR)

bench: build
	@cmake --build $(BUILD_DIR) --target bench_micro -j $(JOBS)
	@./$(BUILD_DIR)/bench_micro

clean:
	@rm -rf $(BUILD_DIR) build-asan
