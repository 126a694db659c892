#!/usr/bin/env bash
# .ci/sanitizers.sh: run by .ci/run after .ci/test.sh: the sanitizer presets of CMakePresets.json,
# each configured, built and tested (cmake --preset P, cmake --build --preset P, ctest --preset P):
#   asan-ubsan  g++ AddressSanitizer + UndefinedBehaviorSanitizer build of everything but the
#               benchmarks; the whole test suite but the label `calibration` (build-asan/): the
#               calibration tests (tests/fit/test_fit_calibration.cpp) are hundreds of repeats of
#               the fits test_fit already runs under the sanitizers, about 12 CPU minutes in
#               Release and several times that instrumented; .ci/test.sh runs them
#   tsan        g++ ThreadSanitizer build of the sweep engine and the program; the tests labelled
#               study: tests/study and the sweep's program tests in tests/cli (build-tsan/)
#   fuzz        clang libFuzzer + ASan + UBSan fuzz targets; each executes its corpus and
#               regression inputs once (-runs=0; no live fuzzing in CI) (build-fuzz/)
# The Python package is off in all three (WALLPUSH_PYTHON=OFF: an instrumented extension would
# need an instrumented interpreter); .ci/test.sh tests it. Prints each preset's wall time. Needs the packages of .ci/setup.sh (clang, libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
for preset in asan-ubsan tsan fuzz; do
  start=$SECONDS
  log="build-$preset-configure.log"
  cmake --preset "$preset" > "$log" 2>&1 || { cat "$log"; exit 1; }
  rm -f "$log"
  cmake --build --preset "$preset" -j"$jobs"
  ctest --preset "$preset" -j"$jobs"
  echo "sanitizers: preset $preset passed in $((SECONDS - start)) s"
done
