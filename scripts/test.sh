#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test.
# The README's test command; .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci --parallel "$(nproc)"
