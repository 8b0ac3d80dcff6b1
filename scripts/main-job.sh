#!/usr/bin/env bash
# Installs what is missing, builds dustsim, and runs the main job: a collision of
# two porous clusters of 1000 grains at 5 m/s with the embedded defaults
# (about a minute on two cores), then plots its time series.
# Usage: scripts/main-job.sh [run folder, default runs/main] [extra dustsim collide options]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release
out="${1:-runs/main}"
shift || true
bin=build/release/dustsim
# --overwrite: the folder of an earlier main job is replaced, so the command can be rerun.
"$bin" collide --out "$out" --overwrite "$@"
# Debian's python3 carries matplotlib; a python3 earlier on PATH may not.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" scripts/plot_timeseries.py "$out/timeseries.csv" "$out/timeseries.png" \
  --title "dustsim collide: energies and contacts"
echo "results: $out/results.json, pictures: $out/final.png $out/final-filling.png, plot: $out/timeseries.png"
