#!/usr/bin/env bash
# Installs what is missing, builds dustsim, and runs the main job.
# Usage: scripts/main-job.sh [output folder, default runs/main]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release
out="${1:-runs/main}"
mkdir -p "$out"
bin=build/release/dustsim
# The material's derived constants, a binary collision and the dimer break-up threshold.
"$bin" material --json > "$out/material.json.tmp" && mv "$out/material.json.tmp" "$out/material.json"
"$bin" pair --v 1 --no-adhesion --json > "$out/pair.json.tmp" && mv "$out/pair.json.tmp" "$out/pair.json"
"$bin" vfrag --json > "$out/vfrag.json.tmp" && mv "$out/vfrag.json.tmp" "$out/vfrag.json"
"$bin" material
"$bin" pair --v 1 --no-adhesion
"$bin" vfrag
echo "results in $out/"
