#!/usr/bin/env bash
# ThreadSanitizer on the threaded code: the OpenMP engine (clang with LLVM's
# libomp and its TSan tool, archer), its pair path under both laws (OneEngine.*:
# 1 to 3 threads, the periodic faces, the history record; 13 s under TSan on
# 2026-12-25), the booking of losses by mechanism on threads and the sweep's
# job threads, in short runs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset tsan
cmake --build --preset tsan --target dustsim dustsim_tests
archer=$(ls /usr/lib/llvm-*/lib/libarcher.so 2>/dev/null | head -n 1 || true)
[ -n "$archer" ] && export OMP_TOOL_LIBRARIES="$archer"
# libomp is not built with TSan: tests/tsan.supp ignores the locks it takes itself.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp"
build/tsan/dustsim_tests --gtest_filter='Invariance.ThreadCount*:Invariance.Sweep*:CollisionJob.*:Checkpoint.*:JkrSpringsPair.ManyGrains*:EnergyByMechanism.PartsFaces*:OneEngine.*'
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/tsan/dustsim collide --set n=600 --set phi=0.2 --set t_end=5e-8 --set run.stop_when_settled=false --set threads=2 --set output.pictures=false --out "$work/run" --quiet
build/tsan/dustsim sweep tests/sweep/tiny-study.toml --parallel 2 --out "$work/sweep" > /dev/null
echo "tsan: no data races reported"
