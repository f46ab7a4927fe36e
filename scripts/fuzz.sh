#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang with ASan and UBSan) in build-fuzz/ and runs each:
# first once over every file of its regression corpus (tests/data/bad/ and the seeds), then
# fuzzing for FUZZ_SECONDS (default 60) from the seeds of tests/data.
#
# Bounds, per input: 1 s (-timeout), no single allocation above 256 MB (-malloc_limit_mb), the
# process under 1024 MB resident including the sanitizers' own memory (-rss_limit_mb), inputs up
# to 1 MB (-max_len). A crash, a sanitizer report, an exception other than InputError, a timeout
# or an allocation beyond the bounds stops the run with a non-zero exit; libFuzzer writes the
# input to build-fuzz/artifacts/. Keep it as a regression case in tests/data/bad/ (cases.tsv).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${FUZZ_SECONDS:-60}
JOBS=${JOBS:-$(nproc)}
targets=(fuzz_pgm fuzz_png fuzz_movingai fuzz_ros_map fuzz_sim_config)

CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOEXPLORE_FUZZ=ON \
  -DCOEXPLORE_BUILD_TESTS=OFF -DCOEXPLORE_BUILD_BENCHMARKS=OFF > "$BUILD.cmake.log" 2>&1 || { cat "$BUILD.cmake.log"; exit 1; }
cmake --build "$BUILD" -j "$JOBS" --target "${targets[@]}"

# The seeds of each target: valid files from tests/data and the malformed ones of tests/data/bad.
seeds() {
  case "$1" in
    fuzz_pgm) ls tests/data/maps/ros/*/*.pgm tests/data/bad/*.pgm ;;
    fuzz_png) ls tests/data/fuzz/png/*.png tests/data/bad/*.png ;;
    fuzz_movingai) ls tests/data/maps/movingai/*.map tests/data/bad/*.map ;;
    fuzz_ros_map) ls tests/data/maps/ros/*/*.yaml tests/data/bad/*.yaml | grep -v '/config_' ;;
    fuzz_sim_config) ls configs/*.yaml tests/data/bad/config_*.yaml ;;
  esac | while read -r f; do [ -f "$f" ] && echo "$f"; done
}

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=64
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$BUILD/artifacts"
bounds=(-timeout=1 -malloc_limit_mb=256 -rss_limit_mb=1024 -max_len=1048576)
for t in "${targets[@]}"; do
  corpus="$BUILD/corpus/$t"
  mkdir -p "$corpus"
  mapfile -t files < <(seeds "$t")
  # Flattened names: several seeds are called map.pgm or map.yaml in their own folders.
  for f in "${files[@]}"; do cp "$f" "$corpus/$(echo "$f" | tr / _)"; done
  echo "fuzz: $t: ${#files[@]} regression and seed files" >&2
  "$BUILD/$t" "${bounds[@]}" "${files[@]}" > "$BUILD/$t.regression.log" 2>&1 || { tail -40 "$BUILD/$t.regression.log"; exit 1; }
  echo "fuzz: $t: fuzzing for $SECONDS_PER_TARGET s" >&2
  if ! "$BUILD/$t" "${bounds[@]}" -max_total_time="$SECONDS_PER_TARGET" -print_final_stats=1 \
       -artifact_prefix="$BUILD/artifacts/$t-" "$corpus" > "$BUILD/$t.log" 2>&1; then
    tail -60 "$BUILD/$t.log"
    echo "fuzz: $t found a failing input: $(ls -t "$BUILD/artifacts/$t-"* 2>/dev/null | head -1)" >&2
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD/$t.log" | tr '\n' ' ' | sed "s/^/fuzz: $t: /" >&2
  echo >&2
done
echo "fuzz: ${#targets[@]} targets, $SECONDS_PER_TARGET s each, no finding" >&2
