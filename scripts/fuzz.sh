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
cmake --build --preset asan --target fuzz_config fuzz_grain_file fuzz_checkpoint
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for target in config grain_file checkpoint; do
  mkdir -p "$scratch/$target"
  echo "fuzzing $target for $seconds s"
  build/asan/fuzz_$target "$scratch/$target" "tests/fuzz/corpus/$target" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$scratch/" 2>&1 | tail -n 4
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzz_$target found a crash"; ls "$scratch"; exit 1; }
done
