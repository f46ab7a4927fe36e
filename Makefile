# coexplore: two commands for a fresh machine.
#   make demo   installs what is missing, builds, runs the default job, writes out/demo/
#   make test   installs what is missing, builds, runs the whole test suite (ctest)
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

.PHONY: all setup build test demo bench clean

all: build

setup:
	@./scripts/setup.sh

build: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > $(BUILD_DIR).cmake.log 2>&1 || (cat $(BUILD_DIR).cmake.log; exit 1)
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	./$(BUILD_DIR)/coexplore run --env maze --seed 1 --mode collab --config configs/paper.yaml --out out/demo
	@echo "demo: wrote out/demo/summary.json, progress.csv, trajectories.png and final_map.png"

bench: build
	@for b in $(BUILD_DIR)/bench_*; do $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).cmake.log
