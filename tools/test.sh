#!/usr/bin/env bash
# Sets up, builds and runs all of morgana's tests: unit + GPU (lavapipe, validation layer) in the default build,
# then the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc)

cmake --preset default
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600 -LE 'soak|slow'  # the long ones: `ctest -L 'soak|slow'`

# The sanitizer run covers the CPU code (the unit tests): only they are built there (not the CLI, the GPU tests).
cmake --preset asan
cmake --build build-asan -j"$jobs" --target morgana_unit_tests
ctest --preset asan -j"$jobs" --timeout 600
