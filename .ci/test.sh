#!/usr/bin/env bash
# .ci/test.sh: README set-up command 2: builds (if needed) and runs the whole test suite with
# ctest. Needs the packages of .ci/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
