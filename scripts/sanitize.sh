#!/usr/bin/env bash
# Builds with AddressSanitizer and UndefinedBehaviorSanitizer (clang, the asan
# preset, which also holds the fuzz targets) and runs the whole test suite
# under them (any report fails the run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset asan
cmake --build --preset asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --preset asan --parallel "$(nproc)"
