#!/usr/bin/env bash
# Builds with AddressSanitizer and UndefinedBehaviorSanitizer (clang, the asan
# preset, which also holds the fuzz targets) and runs the test suite under
# them (any report fails the run). Two tests are left to the ci build, where
# they run in 17 s and 4 s: under the sanitizers they took the longest of the
# tests timed there, 198 s and 108 s (2026-12-25), and their code runs under the
# sanitizers by shorter tests too: `table`'s 24 collisions and outcome table
# by OutcomeTable.*, OutcomeTableWriter.* and the `sweep` test, and
# JkrSpringsCollision.BookedLossesAreTheEnergyDrop's jkr-dt collision by
# JkrSpringsPair.* and EnergyByMechanism.*.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset asan
cmake --build --preset asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --preset asan --parallel "$(nproc)" -E '^(table|JkrSpringsCollision\.BookedLossesAreTheEnergyDrop)$'
