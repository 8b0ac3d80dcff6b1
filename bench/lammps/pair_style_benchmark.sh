#!/usr/bin/env bash
# dustsim's engine against dustsim-lammps (the same law, src/contact/, inside
# LAMMPS; docs/lammps.md) on one state: grain-steps per second, medians of
# alternated repeats, at 1 and 2 threads / MPI ranks.
#
#   bench/lammps/pair_style_benchmark.sh [--run RUN_FOLDER] [--grains N] [--steps S]
#                                        [--repeats K] [--ranks "1 2"] [--workdir DIR]
#
# RUN_FOLDER: a `dustsim collide` run folder whose initial.grains is the state
# (default: a new 2 x N collision set up in the work folder, N = 7200). Both
# codes run S steps (default 2000) from it; LAMMPS's time is its "Loop time"
# with the trajectory dump taken out of the script. Stop other work first:
# the numbers are wall-clock times.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
DUSTSIM=$ROOT/build/release/dustsim
DRIVER=$ROOT/build/release/dustsim-lammps
RUN=""
N=7200
STEPS=2000
REPEATS=3
RANKS="1 2"
WORK=""
while [ $# -gt 0 ]; do
  case "$1" in
    --run) RUN=$2; shift 2 ;;
    --grains) N=$2; shift 2 ;;
    --steps) STEPS=$2; shift 2 ;;
    --repeats) REPEATS=$2; shift 2 ;;
    --ranks) RANKS=$2; shift 2 ;;
    --workdir) WORK=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
for v in N STEPS REPEATS; do
  [[ "${!v}" =~ ^[1-9][0-9]*$ ]] || { echo "$v must be a positive integer, got '${!v}'" >&2; exit 2; }
done
[ -x "$DUSTSIM" ] || { echo "build dustsim first: cmake --build --preset release" >&2; exit 1; }
if [ ! -x "$DRIVER" ]; then
  echo "SKIPPED: build/release/dustsim-lammps is not built (it needs liblammps-dev: scripts/setup.sh)"
  exit 0
fi
[ -n "$WORK" ] || WORK=$(mktemp -d /tmp/dustsim-pair-style-bench.XXXXXX)
mkdir -p "$WORK"
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)

if [ -z "$RUN" ]; then
  RUN=$WORK/state
  if [ ! -f "$RUN/initial.grains" ]; then
    echo "[bench] setting up a 2 x $N collision in $RUN" >&2
    "$DUSTSIM" collide --set n="$N" --set t_end=5e-11 --set run.settle_window=0 --set run.stop_when_settled=false \
      --set output.pictures=false --set output.dumps=false --out "$RUN" --overwrite --quiet >/dev/null
  fi
fi
dt=$(sed -n 's/^time_step = //p' "$RUN/config.toml" | head -1)
duration=$(/usr/bin/python3 -c "print(repr($STEPS * $dt))")
"$DUSTSIM" export-lammps --run "$RUN" --set collision.duration="$duration" --out "$WORK/lammps" --overwrite \
  --dump-every "$STEPS" >/dev/null
sed -i '/^dump/d' "$WORK/lammps/in.collision"
grains=$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$WORK/lammps/initial.data")

dustsim_rate() {  # threads
  "$DUSTSIM" run "$RUN/initial.grains" --config "$RUN/config.toml" --steps "$STEPS" --set threads="$1" --json |
    /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["grain_steps_per_second"])'
}
lammps_rate() {  # ranks
  local loop
  loop=$(cd "$WORK/lammps" && "${MPIRUN[@]}" -np "$1" "$DRIVER" -in in.collision -log none |
    sed -n 's/^Loop time of \([0-9.e+-]*\) on .*/\1/p')
  /usr/bin/python3 -c "print($grains * $STEPS / $loop)"
}
median() { tr ' ' '\n' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

echo "| cores | dustsim (threads) | dustsim-lammps (MPI ranks) | dustsim / dustsim-lammps |"
echo "|---|---|---|---|"
for p in $RANKS; do
  ds=() lm=()
  for _ in $(seq "$REPEATS"); do
    ds+=("$(dustsim_rate "$p")")
    lm+=("$(lammps_rate "$p")")
  done
  d=$(echo "${ds[*]}" | median)
  l=$(echo "${lm[*]}" | median)
  /usr/bin/python3 -c "print(f'| $p | {$d:.3g} | {$l:.3g} | {$d / $l:.2f} |')"
done
echo
echo "$grains grains, $STEPS steps from $RUN/initial.grains; grain-steps per second, medians of $REPEATS alternated runs."
