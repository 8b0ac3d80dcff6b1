#!/usr/bin/env bash
# Side-by-side speed benchmark: dustsim against LAMMPS (pair_style granular),
# optionally LIGGGHTS, on the same state. See bench/lammps/README.md.
#
#   bench/lammps/run_benchmark.sh [N] [steps] [--repeats R] [--compacted]
#       [--with-liggghts] [--out FILE] [--workdir DIR] [--cache DIR] [--fresh]
#       [--binsize B] [--no-checks] [--law ringl2012|jkr-dt]
#
#   N        grains per cluster (default 7200: two clusters, 14,400 grains)
#   steps    time steps per run (default 2000)
#   --repeats R      runs of each configuration (default 3); medians reported
#   --compacted      also a compacted mid-collision state (t = 2e-5 s at 5 m/s;
#                    made once, minutes for N = 7200, then kept in the cache)
#   --with-liggghts  also LIGGGHTS (installs the Debian package liggghts)
#   --out FILE       the results table, Markdown (default /tmp/dustsim-lammps-benchmark.md)
#   --workdir DIR    scratch folder (default: a new folder under /tmp, removed at the end)
#   --cache DIR      where the generated states are kept (default /tmp/dustsim-lammps-bench-cache)
#   --fresh          regenerate the cached states
#   --binsize B      LAMMPS neighbour bin size in m (default 4e-6)
#   --no-checks      skip the untimed kinetic-energy comparison runs
#   --law L          ringl2012 (default: dustsim's reference law against LAMMPS
#                    dmt and hertz+table) or jkr-dt (dustsim's jkr-dt against
#                    LAMMPS jkr + mindlin + sds rolling and twisting, both with
#                    contact history, on clusters bonded at the JKR resting overlap)
#
# Installs the Debian packages lammps (and time, liggghts) when missing; if
# LAMMPS cannot be installed it prints SKIPPED and exits 0.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3

N=7200
STEPS=2000
REPEATS=3
COMPACTED=0
WITH_LIGGGHTS=0
OUT=/tmp/dustsim-lammps-benchmark.md
WORK=""
CACHE=/tmp/dustsim-lammps-bench-cache
FRESH=0
BINSIZE=4e-6
CHECKS=1
LAW=ringl2012
npos=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repeats) REPEATS=$2; shift 2 ;;
    --compacted) COMPACTED=1; shift ;;
    --with-liggghts) WITH_LIGGGHTS=1; shift ;;
    --out) OUT=$2; shift 2 ;;
    --workdir) WORK=$2; shift 2 ;;
    --cache) CACHE=$2; shift 2 ;;
    --fresh) FRESH=1; shift ;;
    --binsize) BINSIZE=$2; shift 2 ;;
    --no-checks) CHECKS=0; shift ;;
    --law) LAW=$2; shift 2 ;;
    -h|--help) sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "unknown option $1 (see --help)" >&2; exit 2 ;;
    *)
      if ! [[ "$1" =~ ^[0-9]+$ ]]; then echo "expected a number, got '$1'" >&2; exit 2; fi
      if [ $npos = 0 ]; then N=$1; elif [ $npos = 1 ]; then STEPS=$1; else
        echo "too many arguments" >&2; exit 2; fi
      npos=$((npos + 1)); shift ;;
  esac
done
for v in N STEPS REPEATS; do
  if ! [[ "${!v}" =~ ^[1-9][0-9]*$ ]]; then echo "$v must be a positive integer" >&2; exit 2; fi
done

say() { echo "[benchmark] $*" >&2; }
case $LAW in
  ringl2012) LAW_SET=(); LMP_CODES=(lammps-dmt lammps-table) ;;
  jkr-dt) LAW_SET=(--set model.contact=jkr-dt); LMP_CODES=(lammps-jkr) ;;
  *) echo "--law: '$LAW' is not a law the benchmark maps (ringl2012 or jkr-dt)" >&2; exit 2 ;;
esac

# ---------------------------------------------------------------- packages
APT_UPDATED=0
apt_install() {
  local sudo=""
  if [ "$(id -u)" != 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo -n"; else return 1; fi
  fi
  if [ $APT_UPDATED = 0 ]; then
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null 2>&1 || return 1
    APT_UPDATED=1
  fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" \
    >/dev/null 2>&1
}

if ! command -v lmp >/dev/null 2>&1; then
  say "lmp not found: installing the Debian package lammps"
  if ! apt_install lammps || ! command -v lmp >/dev/null 2>&1; then
    echo "SKIPPED: LAMMPS (command lmp, Debian package lammps) is not installed and could not be installed"
    exit 0
  fi
fi
TIME=/usr/bin/time
if [ ! -x $TIME ]; then
  say "installing the Debian package time (peak memory)"
  apt_install time || true
fi
[ -x $TIME ] || { say "no /usr/bin/time: peak memory will be n/a"; TIME=""; }
if [ $WITH_LIGGGHTS = 1 ] && ! command -v liggghts >/dev/null 2>&1; then
  say "installing the Debian package liggghts"
  if ! apt_install liggghts || ! command -v liggghts >/dev/null 2>&1; then
    say "LIGGGHTS could not be installed: skipping it"
    WITH_LIGGGHTS=0
  fi
fi

# ---------------------------------------------------------------- dustsim
DUSTSIM="$ROOT/build/release/dustsim"
# LAMMPS and LIGGGHTS cannot clip the damped repulsion at zero: dustsim runs its
# unclipped variant of the normal law here, the one the mapping reproduces (README.md).
UNCLIPPED=(--set model.clip_repulsion=false)
if [ ! -x "$DUSTSIM" ]; then
  say "building dustsim (cmake --preset release)"
  command -v cmake >/dev/null 2>&1 || "$ROOT/scripts/setup.sh"
  built=0
  for try in 1 2 3 4 5; do
    if (cd "$ROOT" && cmake --preset release >/dev/null && cmake --build --preset release >/dev/null); then
      built=1; break
    fi
    say "build failed or busy (try $try); retrying in 30 s"; sleep 30
  done
  [ $built = 1 ] && [ -x "$DUSTSIM" ] || { echo "could not build dustsim" >&2; exit 1; }
fi

# ---------------------------------------------------------------- 2 ranks
MPIRUN=()
LMP2_MODE=none
if command -v mpirun >/dev/null 2>&1; then
  MPIRUN=(mpirun -np 2)
  if [ "$(id -u)" = 0 ]; then MPIRUN+=(--allow-run-as-root); fi
  if [ "$(nproc)" -lt 2 ]; then MPIRUN+=(--oversubscribe); fi
  if "${MPIRUN[@]}" true >/dev/null 2>&1; then LMP2_MODE=mpi; else MPIRUN=(); fi
fi
if [ $LMP2_MODE = none ] && lmp -h 2>/dev/null | grep -q "OPENMP"; then LMP2_MODE=omp; fi
if [ $LMP2_MODE = none ]; then
  say "no working mpirun and no OPENMP package in lmp: skipping LAMMPS at 2 ranks"
fi

# ---------------------------------------------------------------- folders, states
CLEAN_WORK=0
if [ -z "$WORK" ]; then WORK=$(mktemp -d /tmp/dustsim-lammps-bench.XXXXXX); CLEAN_WORK=1; fi
mkdir -p "$WORK" "$CACHE"
WORK=$(cd "$WORK" && pwd)
cleanup() { if [ $CLEAN_WORK = 1 ]; then rm -rf "$WORK"; fi; }
trap cleanup EXIT

"$DUSTSIM" material --json > "$WORK/material.json"

make_state() {  # name t_end -> path of the state file
  local name=$1 tend=$2 f="$CACHE/$1-n$N${LAW_SET:+-$LAW}.grains"
  if [ $FRESH = 1 ] || [ ! -s "$f" ]; then
    say "making the $name state: dustsim collide --set n=$N --set v=5 --set t_end=$tend"
    local tmp="$WORK/collide-$name"
    "$DUSTSIM" collide --set n="$N" --set t_end="$tend" --set run.stop_when_settled=false --set v=5 "${UNCLIPPED[@]}" "${LAW_SET[@]}" --out "$tmp" --quiet >/dev/null
    if [ "$name" = initial ]; then cp "$tmp/initial.grains" "$f.tmp"; else cp "$tmp/final.grains" "$f.tmp"; fi
    mv "$f.tmp" "$f"
    rm -rf "$tmp"
  fi
  echo "$f"
}
STATES=(initial)
declare -A STATE_FILE
STATE_FILE[initial]=$(make_state initial 1e-8)
if [ $COMPACTED = 1 ]; then
  STATES+=(compacted)
  STATE_FILE[compacted]=$(make_state compacted 2e-5)
fi

for s in "${STATES[@]}"; do
  lig=()
  if [ $WITH_LIGGGHTS = 1 ]; then lig=(--liggghts "$WORK/$s.lig"); fi
  "$PY" "$HERE/grains_to_lammps.py" "${STATE_FILE[$s]}" --data "$WORK/$s.data" \
    --input "$WORK/$s.in" "${lig[@]}" --steps "$STEPS" --material-json "$WORK/material.json" \
    --binsize "$BINSIZE" --sort-binsize "$BINSIZE"
  # the same law with the adhesion as a tabulated pair force next to hertz/material
  # (pair_style hybrid/overlay): avoids the DMT friction-cap bug (see README.md)
  "$PY" "$HERE/grains_to_lammps.py" "${STATE_FILE[$s]}" --data "$WORK/$s.data" \
    --input "$WORK/$s.table.in" --steps "$STEPS" --material-json "$WORK/material.json" \
    --binsize "$BINSIZE" --sort-binsize "$BINSIZE" --adhesion-style table
  # jkr-dt's closest LAMMPS law (README.md, "The jkr-dt law")
  "$PY" "$HERE/grains_to_lammps.py" "${STATE_FILE[$s]}" --data "$WORK/$s.data" \
    --input "$WORK/$s.jkr.in" --steps "$STEPS" --material-json "$WORK/material.json" \
    --binsize "$BINSIZE" --sort-binsize "$BINSIZE" --adhesion-style jkr
done

# ---------------------------------------------------------------- runs
RAW="$WORK/raw.csv"
echo "code,threads,state,rep,grain_steps_per_second,loop_seconds,peak_rss_kb,grains,ke_ratio" > "$RAW"

rss_of() {  # sum of 'Maximum resident set size' over the files given
  local sum=0 f v
  for f in "$@"; do
    [ -s "$f" ] || { echo ""; return; }
    v=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$f")
    [ -n "$v" ] || { echo ""; return; }
    sum=$((sum + v))
  done
  echo $sum
}

run_dustsim() {  # state threads rep
  local s=$1 t=$2 rep=$3 out="$WORK/ds.json" tf="$WORK/time.ds"
  rm -f "$tf"
  if [ -n "$TIME" ]; then
    $TIME -v -o "$tf" "$DUSTSIM" run "${STATE_FILE[$s]}" --steps "$STEPS" --set threads="$t" "${UNCLIPPED[@]}" "${LAW_SET[@]}" --json > "$out"
  else
    "$DUSTSIM" run "${STATE_FILE[$s]}" --steps "$STEPS" --set threads="$t" "${UNCLIPPED[@]}" "${LAW_SET[@]}" --json > "$out"
  fi
  local vals
  vals=$("$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["grain_steps_per_second"], j["seconds"], j["grains"])' "$out")
  set -- $vals
  echo "dustsim,$t,$s,$rep,$1,$2,$(rss_of "$tf"),$3," >> "$RAW"
}

input_of() {  # code state -> "executable input"
  case $1 in
    lammps-dmt) echo "lmp $2.in" ;;
    lammps-table) echo "lmp $2.table.in" ;;
    lammps-jkr) echo "lmp $2.jkr.in" ;;
    liggghts) echo "liggghts $2.lig" ;;
  esac
}

ke_ratio() {  # log: kinetic energy at the last thermo step over the first
  awk '/^ *Step/ {h = 1; next} h && NF == 5 && $1 ~ /^[0-9]+$/ {if (first == "") first = $4; last = $4}
       /^Loop time/ {h = 0} END {if (first + 0 > 0) printf "%.6g", last / first; else print "nan"}' "$1"
}

run_lmp() {  # code(lammps-dmt|lammps-table|lammps-jkr|liggghts) state ranks rep
  local code=$1 s=$2 r=$3 rep=$4 exe inp log
  log="$WORK/$code.log"
  read -r exe inp <<< "$(input_of "$code" "$s")"
  rm -f "$log" "$WORK"/time."$code".*
  local cmd=("$exe" -in "$inp" -log "$log" -screen none)
  local wrap=()
  if [ -n "$TIME" ]; then
    wrap=(sh -c 'exec '"$TIME"' -v -o "$0.${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}" "$@"' "$WORK/time.$code")
  fi
  local rc=0
  if [ "$r" = 1 ]; then
    (cd "$WORK" && "${wrap[@]}" "${cmd[@]}") >/dev/null 2>&1 || rc=$?
  elif [ $LMP2_MODE = mpi ]; then
    (cd "$WORK" && "${MPIRUN[@]}" "${wrap[@]}" "${cmd[@]}") >/dev/null 2>&1 || rc=$?
  else
    (cd "$WORK" && "${wrap[@]}" "${cmd[@]}" -sf omp -pk omp 2) >/dev/null 2>&1 || rc=$?
  fi
  local lt loop atoms
  lt=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on .* with \([0-9]*\) atoms.*/\1 \2/p' "$log" | head -1)
  if [ $rc != 0 ] || [ -z "$lt" ]; then
    local why
    why=$(grep -m1 '^ERROR' "$log" | tr ',' ';' || true)
    say "$code, $r rank(s), $s, run $rep failed: ${why:-exit status $rc}"
    echo "$code,$r,$s,$rep,,,,,failed: ${why:-exit status $rc}" >> "$RAW"
    return 0
  fi
  loop=${lt% *}
  atoms=${lt#* }
  local rss=""
  if [ -n "$TIME" ]; then rss=$(rss_of "$WORK"/time."$code".*); fi
  local gsps
  gsps=$("$PY" -c "print($atoms * $STEPS / $loop)")
  echo "$code,$r,$s,$rep,$gsps,$loop,$rss,$atoms,$(ke_ratio "$log")" >> "$RAW"
}

LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)
T0=$(date +%s)
for s in "${STATES[@]}"; do
  for rep in $(seq 1 "$REPEATS"); do
    say "state $s, round $rep of $REPEATS"
    run_dustsim "$s" 1 "$rep"
    run_dustsim "$s" 2 "$rep"
    for code in "${LMP_CODES[@]}"; do
      run_lmp $code "$s" 1 "$rep"
      if [ $LMP2_MODE != none ]; then run_lmp $code "$s" 2 "$rep"; fi
    done
    if [ $WITH_LIGGGHTS = 1 ] && [ $LAW = ringl2012 ]; then
      run_lmp liggghts "$s" 1 "$rep"
      if [ $LMP2_MODE = mpi ]; then run_lmp liggghts "$s" 2 "$rep"; fi
    fi
  done
done
LOAD_END=$(cut -d' ' -f1-3 /proc/loadavg)

# untimed: kinetic energies after the same steps, dustsim vs LAMMPS (1 rank)
KE="$WORK/ke.csv"
echo "state,code,translational,rotational" > "$KE"
if [ $CHECKS = 1 ]; then
  for s in "${STATES[@]}"; do
    say "kinetic-energy check, state $s"
    "$DUSTSIM" run "${STATE_FILE[$s]}" --steps "$STEPS" --set threads=1 "${UNCLIPPED[@]}" "${LAW_SET[@]}" --out "$WORK/ds-final.grains" >/dev/null
    "$PY" - "$WORK/ds-final.grains" "$s" >> "$KE" <<'EOF'
import json, math, sys
et = er = 0.0
with open(sys.argv[1]) as f:
    f.readline(); meta = json.loads(f.readline()[2:]); f.readline()
    rho = float(meta["density"])
    for line in f:
        p = line.split()
        if len(p) != 12: continue
        r = float(p[2]); m = 4.0 / 3.0 * math.pi * r ** 3 * rho; I = 0.4 * m * r * r
        v = [float(x) for x in p[6:9]]; w = [float(x) for x in p[9:12]]
        et += 0.5 * m * sum(x * x for x in v); er += 0.5 * I * sum(x * x for x in w)
print(f"{sys.argv[2]},dustsim,{et!r},{er!r}")
EOF
    for code in "${LMP_CODES[@]}" liggghts; do
      if [ $code = liggghts ] && { [ $WITH_LIGGGHTS = 0 ] || [ $LAW != ringl2012 ]; }; then continue; fi
      read -r exe inp <<< "$(input_of "$code" "$s")"
      (cd "$WORK" && "$exe" -in "$inp" -log "$WORK/ke-$code.log" -screen none) >/dev/null 2>&1 || true
      awk -v s="$s" -v c="$code" -v n="$STEPS" '$1 == n && NF == 5 && $2 ~ /^[0-9.e+-]+$/ {l = $0}
        END {split(l, a, " "); if (l != "") print s "," c "," a[4] "," a[5]}' "$WORK/ke-$code.log" >> "$KE"
    done
  done
fi
T1=$(date +%s)

# ---------------------------------------------------------------- table
LMP_VERSION=$(awk 'NR==1 {print; exit}' "$WORK/${LMP_CODES[0]}.log" 2>/dev/null || true)
LIG_VERSION=""
if [ $WITH_LIGGGHTS = 1 ]; then
  LIG_VERSION=$(awk 'NR==1 {print; exit}' "$WORK/liggghts.log" 2>/dev/null || true)
fi
MPI_DESC=""
if [ $LMP2_MODE = mpi ]; then MPI_DESC="${MPIRUN[*]}"; fi
DS_VERSION=$("$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j.get("code",{}).get("version","?"), j.get("code",{}).get("git","?"))' "$WORK/ds.json")
CPU=$(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo)
mkdir -p "$(dirname "$OUT")"
"$PY" - "$RAW" "$KE" "$OUT" <<EOF
import csv, statistics, sys
raw, ke_path, out = sys.argv[1:4]
rows = list(csv.DictReader(open(raw)))

def blew_up(r):
    # failed, or kinetic energy at the end more than 1.5 times that at the start
    if r["ke_ratio"].startswith("failed") or not r["grain_steps_per_second"]:
        return True
    try:
        x = float(r["ke_ratio"])
    except ValueError:
        return r["code"] != "dustsim"
    return not (x == x and x < 1.5)

groups = {}
for r in rows:
    groups.setdefault((r["code"], int(r["threads"]), r["state"]), []).append(r)
good = {k: [r for r in v if r["code"] == "dustsim" or not blew_up(r)] for k, v in groups.items()}
med = {k: statistics.median(float(r["grain_steps_per_second"]) for r in v) for k, v in good.items() if v}
order = {"dustsim": 0, "lammps-dmt": 1, "lammps-table": 2, "lammps-jkr": 3, "liggghts": 4}
states = ["initial", "compacted"]
keys = sorted(groups, key=lambda k: (states.index(k[2]), k[1], order[k[0]]))
name = {"dustsim": "dustsim $LAW", "lammps-dmt": "LAMMPS dmt", "lammps-table": "LAMMPS hertz+table",
        "lammps-jkr": "LAMMPS jkr+mindlin", "liggghts": "LIGGGHTS"}
lines = []
lines.append("# dustsim vs LAMMPS speed benchmark")
lines.append("")
lines.append(f"- date: $(date -u +%Y-%m-%dT%H:%M:%SZ); machine: $(nproc) cores, ${CPU}; $(uname -sr)")
lines.append(f"- grains: {2 * int('$N')} (N = $N per cluster), {int('$STEPS')} steps of 50 ps per run, "
             f"$REPEATS runs per configuration, medians (runs interleaved)")
lines.append("- dustsim $DS_VERSION; ${LMP_VERSION}${LIG_VERSION:+; $LIG_VERSION}")
lines.append("- LAMMPS at 2 ranks: ${LMP2_MODE} (${MPI_DESC}); dustsim at 2: OpenMP threads (--set threads=2)")
lines.append("- load average at start / end: $LOAD_START / $LOAD_END; wall time $((T1 - T0)) s")
lines.append("- grain-steps/s: dustsim's own report (loop time); LAMMPS/LIGGGHTS: atoms x steps / 'Loop time'")
lines.append("- peak memory: /usr/bin/time 'Maximum resident set size', summed over ranks")
if "$LAW" == "jkr-dt":
    lines.append("- dustsim jkr-dt (--set model.contact=jkr-dt) on clusters bonded at the JKR resting overlap; "
                 "LAMMPS jkr+mindlin: pair granular jkr + damping viscoelastic + tangential mindlin + "
                 "rolling sds + twisting sds, with contact history, each spring's cap matched to "
                 "Wada et al.'s critical displacement at equilibrium (README.md, 'The jkr-dt law')")
else:
  lines.append("- LAMMPS dmt: pair granular dmt + damping viscoelastic + tangential linear_nohistory + "
             "rolling sds + twisting sds. LAMMPS hertz+table: the same law with hertz/material in "
             "pair granular and the constant adhesion as pair table (hybrid/overlay). With dmt this "
             "LAMMPS version caps the friction with an uninitialised variable (see README.md) and "
             "some runs blow up; runs that fail or whose kinetic energy grows more than 1.5 times "
             "are left out of the medians and counted under 'blown up'")
lines.append("")
lines.append("| code | threads/ranks | state | median grain-steps/s | min - max | peak RSS [MB] | RSS per grain [kB] | dustsim / this | blown up |")
lines.append("|---|---|---|---|---|---|---|---|---|")
for k in keys:
    code, t, s = k
    g = groups[k]
    nbad = len(g) - len(good[k])
    if not good[k]:
        lines.append(f"| {name[code]} | {t} | {s} | (all runs blew up) | | | | | {nbad}/{len(g)} |")
        continue
    vals = [float(r["grain_steps_per_second"]) for r in good[k]]
    rss = [int(r["peak_rss_kb"]) for r in good[k] if r["peak_rss_kb"]]
    grains = int(float(good[k][0]["grains"]))
    rss_med = statistics.median(rss) if rss else None
    ratio = ""
    ds = med.get(("dustsim", t, s))
    if code != "dustsim" and ds:
        ratio = f"{ds / med[k]:.2f}"
    lines.append(f"| {name[code]} | {t} | {s} | {med[k]:.3g} | {min(vals):.3g} - {max(vals):.3g} | "
                 + (f"{rss_med / 1024:.1f} | {rss_med / grains:.2f}" if rss_med else "n/a | n/a")
                 + f" | {ratio} | {'' if code == 'dustsim' else f'{nbad}/{len(g)}'} |")
ke = list(csv.DictReader(open(ke_path)))
if ke:
    lines.append("")
    lines.append("Same problem? Kinetic energy after the same steps (untimed runs, 1 thread/rank):")
    lines.append("")
    lines.append("| state | code | translational [J] | rotational [J] | rel. diff. translational vs dustsim |")
    lines.append("|---|---|---|---|---|")
    ref = {r["state"]: float(r["translational"]) for r in ke if r["code"] == "dustsim"}
    for r in ke:
        d = "" if r["code"] == "dustsim" else f"{float(r['translational']) / ref[r['state']] - 1:+.2e}"
        lines.append(f"| {r['state']} | {name[r['code']]} | {float(r['translational']):.6e} | "
                     f"{float(r['rotational']):.6e} | {d} |")
lines.append("")
lines.append("Raw runs:")
lines.append("")
lines.append("| code | threads/ranks | state | run | grain-steps/s | loop s | peak RSS kB | KE end/start |")
lines.append("|---|---|---|---|---|---|---|---|")
def num(x, fmt):
    return format(float(x), fmt) if x else ""
for r in rows:
    lines.append(f"| {name[r['code']]} | {r['threads']} | {r['state']} | {r['rep']} | "
                 f"{num(r['grain_steps_per_second'], '.4g')} | {num(r['loop_seconds'], '.4g')} | "
                 f"{r['peak_rss_kb']} | {r['ke_ratio']} |")
text = "\n".join(lines) + "\n"
open(out, "w").write(text)
print(text)
EOF
say "table written to $OUT"
load1=${LOAD_START%% *}
if "$PY" -c "import sys; sys.exit(0 if float('$load1') > 0.5 else 1)"; then
  say "WARNING: load average $load1 at the start: other processes were using the CPU; 2-thread/2-rank numbers are unreliable"
fi
