# coexplore: two commands for a fresh machine.
#   make demo   installs what is missing, builds, runs the default job, writes out/demo/
#   make test   installs what is missing, builds, runs the whole test suite (ctest)
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

SANITIZE_DIR ?= build-sanitize
TSAN_DIR ?= build-tsan
# The tests of the code that runs on two threads (the worker, the laser, the field's two
# subtrees, the trajectory's two axes, the coordinator and whole runs on one thread and two).
TSAN_TESTS ?= WorkerThread.*:Laser.*:ObservableSet.*:ViewFallback.AWorker*:MultifrontalLaplace.*:DirectField.*:Bernstein.*:Coordinator.*:Simulator.TheSecondThreadChangesNoDecision

.PHONY: all setup build test test-sanitize test-tsan fuzz soak demo bench clean

all: build

setup:
	@./scripts/setup.sh

build: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > $(BUILD_DIR).cmake.log 2>&1 || (cat $(BUILD_DIR).cmake.log; exit 1)
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The library, the tool and the test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (no recovery: the first finding fails the test), in a build directory of its own.
test-sanitize: setup
	@cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOEXPLORE_SANITIZE=ON -DCOEXPLORE_BUILD_BENCHMARKS=OFF > $(SANITIZE_DIR).cmake.log 2>&1 || (cat $(SANITIZE_DIR).cmake.log; exit 1)
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS)

# The two-thread tests (TSAN_TESTS) under ThreadSanitizer, stopping at the first report, in a
# build directory of its own; the tests are listed when they run (PRE_TEST), not at build time.
test-tsan: setup
	@cmake -S . -B $(TSAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOEXPLORE_BUILD_BENCHMARKS=OFF -DCOEXPLORE_BUILD_ROS=OFF \
	  -DCMAKE_CXX_FLAGS=-fsanitize=thread -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
	  -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST > $(TSAN_DIR).cmake.log 2>&1 || (cat $(TSAN_DIR).cmake.log; exit 1)
	@cmake --build $(TSAN_DIR) -j $(JOBS) --target coexplore_tests
	TSAN_OPTIONS=halt_on_error=1:exitcode=66 $(TSAN_DIR)/coexplore_tests --gtest_brief=1 --gtest_filter='$(TSAN_TESTS)'

# The libFuzzer targets of the file loaders, FUZZ_SECONDS (default 60) each, in build-fuzz/.
fuzz: setup
	@./scripts/fuzz.sh

demo: build
	./$(BUILD_DIR)/coexplore run --env maze --seed 1 --mode collab --config configs/paper.yaml --out out/demo
	@echo "demo: wrote out/demo/summary.json, progress.csv, trajectories.png and final_map.png"

# The Google Benchmarks, the replay of the recorded UGV calls and the team of 4's per-frame work.
bench: build
	@for b in $(filter-out %/bench_ugv_calls %/bench_team_decide,$(wildcard $(BUILD_DIR)/bench_*)); do \
	  $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true || exit 1; done
	$(BUILD_DIR)/bench_ugv_calls tests/data/ugv_calls/*.bin
	$(BUILD_DIR)/bench_team_decide

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).cmake.log $(SANITIZE_DIR) $(SANITIZE_DIR).cmake.log build-fuzz build-fuzz.cmake.log
