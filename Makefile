# The two commands of README.md:
#   make run   set up, build, and run the main job
#   make test  set up, build, and pass every test
BUILD_DIR ?= build
JOBS ?= 2
RUN_DIR ?= runs/$(shell date -u +%Y%m%dT%H%M%SZ)

.PHONY: run test build deps bench clean

deps:
	bash scripts/install-deps
	bash scripts/install-node-deps

build: deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	bash scripts/run-main-job $(BUILD_DIR) $(RUN_DIR)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	$(BUILD_DIR)/bench/dds/bench_dds_roundtrip --seconds 8

clean:
	rm -rf $(BUILD_DIR)
