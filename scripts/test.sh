#!/usr/bin/env bash
# Every test: set up and build, run the GoogleTest suites under ctest, then
# the same suites in an AddressSanitizer + UndefinedBehaviorSanitizer build,
# then each libFuzzer target for a bounded time.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
jobs=$(nproc)

echo "== tests" >&2
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== tests under AddressSanitizer and UndefinedBehaviorSanitizer" >&2
# Debug keeps Eigen's and our assertions; -O1 inlines the expression
# templates of Eigen and of Ceres' Jets, without which the solver's tests run
# some fifteen times slower under the sanitizers.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 -DTENON_SANITIZE=address,undefined \
      -DTENON_BUILD_BENCHMARKS=OFF >&2
cmake --build build-asan -j "$jobs" >&2
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/fuzz/lsan-suppressions.txt" ctest --test-dir build-asan --output-on-failure -j "$jobs"

echo "== fuzzing" >&2
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DTENON_BUILD_FUZZERS=ON -DTENON_BUILD_TESTS=OFF -DTENON_BUILD_BENCHMARKS=OFF >&2
cmake --build build-fuzz -j "$jobs" --target tenon_fuzz_loader tenon_fuzz_tasks tenon_fuzz_mesh >&2
fuzz_seconds=${TENON_FUZZ_SECONDS:-60}
for target in loader tasks mesh; do
  corpus=$(mktemp -d)
  cp fuzz/corpus/"$target"/* "$corpus"/
  LSAN_OPTIONS=suppressions="$PWD/fuzz/lsan-suppressions.txt" build-fuzz/fuzz/tenon_fuzz_$target -max_total_time="$fuzz_seconds" -max_len=65536 -rss_limit_mb=2048 \
    -timeout=10 "$corpus" 2>"build-fuzz/fuzz-$target.log" || { tail -50 "build-fuzz/fuzz-$target.log"; exit 1; }
  echo "fuzz $target: $(grep -c . "build-fuzz/fuzz-$target.log") log lines, no crash in ${fuzz_seconds}s" >&2
  rm -rf "$corpus"
done
echo "all tests passed" >&2
