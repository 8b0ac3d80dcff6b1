#!/usr/bin/env bash
# Builds the libFuzzer targets (in the clang ASan + UBSan build that
# scripts/sanitize.sh also uses) and runs each for a
# bounded time, starting from the corpus in tests/fuzz/corpus/ (left unchanged:
# new inputs go to a scratch folder). Usage: scripts/fuzz.sh [seconds per target, default 20]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
scripts/setup.sh
cmake --preset asan
cmake --build --preset asan --target fuzz_config fuzz_grain_file fuzz_checkpoint fuzz_lammps_dump
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for target in config grain_file checkpoint lammps_dump; do
  mkdir -p "$scratch/$target"
  echo "fuzzing $target for $seconds s"
  status=0
  build/asan/fuzz_$target "$scratch/$target" "tests/fuzz/corpus/$target" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$scratch/" > "$scratch/$target.log" 2>&1 ||
    status=$?
  if [ "$status" -ne 0 ]; then
    echo "fuzz_$target failed (status $status):"
    grep -E -A 12 "ERROR|runtime error|deadly signal|timeout|out-of-memory" "$scratch/$target.log" | head -n 40
    for crash in "$scratch"/crash-* "$scratch"/timeout-* "$scratch"/oom-*; do
      [ -e "$crash" ] && { echo "input ($crash), base64:"; base64 "$crash" | head -n 20; }
    done
    exit 1
  fi
  tail -n 5 "$scratch/$target.log"
done
