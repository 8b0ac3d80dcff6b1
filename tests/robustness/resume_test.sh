#!/usr/bin/env bash
# Checkpoint and restart of `dustsim collide`:
#  1. a run killed with SIGKILL after a checkpoint, then resumed, ends with the
#     same final state (bit for bit), the same time series (with the losses
#     by mechanism) and the same count of neighbour builds as an uninterrupted
#     run, with one thread and with two;
#  2. SIGTERM makes a run write a checkpoint and exit with status 143 and a
#     message; resuming it also ends identically;
#  3. a run with open boundaries, killed while its settle window runs (after
#     fragments have escaped), stops at the same step with the same census,
#     escaped grains and settle log as an uninterrupted one.
# Usage: resume_test.sh DUSTSIM WORK_DIR
set -euo pipefail
dustsim=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 60,000 steps: the first checkpoint comes at step 4000, so the kill always
# lands midway (under the sanitizers too, where a run takes 15 times longer).
settings=(--set n=150 --set phi=0.17 --set t_end=3e-6 --set run.settle_window=1e-6 --set box=2e-4 --set v=10 --set seed=4 --set output.thermo_every=1000
          --set output.checkpoint_every=4000 --set output.pictures=false --set output.dumps=false --quiet)

wait_for_checkpoint() {
  for _ in $(seq 1 1000); do
    [ -s "$1/checkpoint.bin" ] && return 0
    sleep 0.01
  done
  return 1
}

# Starts `collide ARGS... --out DIR` and kills it with SIGKILL (nothing gets a
# chance to run; the last checkpoint must do) once it has written one; LABEL
# prefixes the failure messages.
run_and_kill() {  # LABEL DIR ARGS...
  local label=$1 dir=$2
  shift 2
  "$dustsim" collide "$@" --out "$dir" > /dev/null &
  local pid=$!
  wait_for_checkpoint "$dir" || fail "${label}no checkpoint appeared"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  [ ! -e "$dir/results.json" ] || fail "${label}the run finished before it was killed: make it longer"
}

same_run() {  # reference folder, resumed folder
  cmp -s "$1/final.grains" "$2/final.grains" || fail "$2: final state differs from the uninterrupted run"
  cmp -s "$1/timeseries.csv" "$2/timeseries.csv" || fail "$2: time series differs from the uninterrupted run"
  grep -q '"resumed_from_step": [1-9]' "$2/results.json" || fail "$2: results.json does not record the resume"
  # The neighbour builds of the whole run: the resumed one's count goes on from the checkpoint's.
  cmp -s <(grep '"neighbor_builds"' "$1/results.json") <(grep '"neighbor_builds"' "$2/results.json") ||
    fail "$2: neighbor_builds $(grep '"neighbor_builds"' "$2/results.json") differs from the uninterrupted run's"
}

# With the reference law's losses booked by mechanism (output.energy_by_mechanism):
# the checkpoint keeps them, and the time series' lost_* columns match too.
booked=(--set output.energy_by_mechanism=true)
for threads in 1 2; do
  ref="$work/ref-$threads"
  "$dustsim" collide "${settings[@]}" "${booked[@]}" --set threads=$threads --out "$ref" > /dev/null
  head -1 "$ref/timeseries.csv" | grep -q ',lost_damping,' || fail "no lost_* columns in the time series"

  killed="$work/killed-$threads"
  run_and_kill "" "$killed" "${settings[@]}" "${booked[@]}" --set threads=$threads
  "$dustsim" collide --resume "$killed" --quiet > /dev/null
  same_run "$ref" "$killed"
done

# The jkr-dt law: its contacts' history (formed contacts, pointers, twist,
# losses) goes into the checkpoint; a resumed run ends bit for bit as an
# uninterrupted one, with one thread and with two. A checkpoint is resumed
# only under the law it was written with.
jkr=(--set model.contact=jkr-dt)
for threads in 1 2; do
  ref="$work/jkr-ref-$threads"
  "$dustsim" collide "${settings[@]}" "${jkr[@]}" --set threads=$threads --out "$ref" > /dev/null
  grep -q '"contact_law": "jkr-dt"' "$ref/results.json" || fail "jkr-dt: results.json does not name the law"
  killed="$work/jkr-killed-$threads"
  run_and_kill "jkr-dt: " "$killed" "${settings[@]}" "${jkr[@]}" --set threads=$threads
  if [ "$threads" = 1 ]; then
    cp -r "$killed" "$work/jkr-wrong-law"
    sed -i "s/^contact = 'jkr-dt'/contact = 'ringl2012'/" "$work/jkr-wrong-law/config.toml"
    status=0
    "$dustsim" collide --resume "$work/jkr-wrong-law" --quiet > /dev/null 2> "$work/wrong-law.err" || status=$?
    [ "$status" -eq 2 ] || fail "a checkpoint of another law: exit status $status, expected 2"
    grep -q 'contact law "jkr-dt"' "$work/wrong-law.err" || fail "a checkpoint of another law: $(cat "$work/wrong-law.err")"
  fi
  "$dustsim" collide --resume "$killed" --quiet > /dev/null
  same_run "$ref" "$killed"
done

# A disk that fills up while a checkpoint is written (a file-size limit,
# ulimit -f, with SIGXFSZ ignored, so that write() fails with EFBIG as it
# fails with ENOSPC on a full disk): the run stops with an error, the old
# checkpoint is intact, no temporary is left, and resuming once there is room
# ends as the uninterrupted run.
full="$work/full"
run_and_kill "disk full: " "$full" "${settings[@]}" "${booked[@]}" --set threads=1
cp "$full/checkpoint.bin" "$work/full-checkpoint.bin"
limit_kib=$(( $(stat -c %s "$full/checkpoint.bin") / 2048 ))  # half the checkpoint
[ "$(stat -c %s "$full/timeseries.csv")" -lt $((limit_kib * 1024 / 2)) ] ||
  fail "disk full: the time series would reach the file-size limit before the checkpoint does"
status=0
(trap '' XFSZ; ulimit -f "$limit_kib"; exec "$dustsim" collide --resume "$full" --quiet) > /dev/null 2> "$work/full.err" ||
  status=$?
[ "$status" -ne 0 ] || fail "disk full: the run went on"
grep -q "checkpoint.bin.tmp.*failed (disk full?)" "$work/full.err" || fail "disk full: unclear message: $(cat "$work/full.err")"
cmp -s "$full/checkpoint.bin" "$work/full-checkpoint.bin" || fail "disk full: the old checkpoint changed"
if ls "$full" | grep -q '\.tmp\.'; then fail "disk full: a temporary file was left: $(ls "$full")"; fi
"$dustsim" collide --resume "$full" --quiet > /dev/null
same_run "$work/ref-1" "$full"

# SIGTERM: a clean stop with a fresh checkpoint.
term="$work/term"
"$dustsim" collide "${settings[@]}" --set threads=1 --set output.checkpoint_every=0 --out "$term" > /dev/null 2> "$work/term.err" &
pid=$!
for _ in $(seq 1 1000); do [ -s "$term/timeseries.csv" ] && [ "$(wc -l < "$term/timeseries.csv")" -ge 4 ] && break; sleep 0.01; done
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 143 ] || fail "SIGTERM: exit status $status, expected 143"
grep -q "checkpoint written" "$work/term.err" || fail "SIGTERM: no message: $(cat "$work/term.err")"
[ -s "$term/checkpoint.bin" ] || fail "SIGTERM: no checkpoint"
"$dustsim" collide --resume "$term" --quiet > /dev/null
# This run does not book the losses by mechanism, ref-1 does: the booking
# leaves the motion as it is, bit for bit (the same state, the same first
# nine columns of the time series).
cmp -s "$work/ref-1/final.grains" "$term/final.grains" || fail "SIGTERM (unbooked): final state differs from ref-1 (booked)"
cmp -s <(cut -d, -f1-9 "$work/ref-1/timeseries.csv") "$term/timeseries.csv" ||
  fail "SIGTERM (unbooked): time series differs from ref-1's first nine columns"
grep -q '"resumed_from_step": [1-9]' "$term/results.json" || fail "$term: results.json does not record the resume"

# Open boundaries and the settle test: the run settles at 8.2e-6 s (step
# 164,000) after 26 fragments escaped; kill it once the settle log passes
# step 140,000 (a check every 4000 steps: inside the window that ends in the verdict).
open=(--set n=150 --set phi=0.17 --set v=40 --set box=2e-4 --set boundary=open --set t_end=2e-5
      --set run.settle_window=2e-6 --set threads=1 --set output.checkpoint_every=4000 --set output.pictures=false
      --set output.dumps=false --quiet)
"$dustsim" collide "${open[@]}" --out "$work/open-ref" > /dev/null
grep -q '"end_reason": "settled"' "$work/open-ref/results.json" || fail "open boundaries: the reference run did not settle"
grep -q '"fragments": [1-9]' "$work/open-ref/results.json" || fail "open boundaries: nothing escaped"
open_killed="$work/open-killed"
"$dustsim" collide "${open[@]}" --out "$open_killed" > /dev/null &
pid=$!
for _ in $(seq 1 2000); do
  [ -s "$open_killed/settle.csv" ] && [ "$(wc -l < "$open_killed/settle.csv")" -ge 36 ] && break
  sleep 0.005
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
[ ! -e "$open_killed/results.json" ] || fail "open boundaries: the run finished before it was killed"
"$dustsim" collide --resume "$open_killed" --quiet > /dev/null
same_run "$work/open-ref" "$open_killed"
for f in settle.csv escaped.grains; do
  cmp -s "$work/open-ref/$f" "$open_killed/$f" || fail "open boundaries: $f differs after the resume"
done
grep '"steps_run"' "$work/open-ref/results.json" > "$work/a" && grep '"steps_run"' "$open_killed/results.json" > "$work/b"
cmp -s "$work/a" "$work/b" || fail "open boundaries: the resumed run stopped at another step"

# Resuming with other settings is refused; a corrupt checkpoint is an error, not a crash.
if "$dustsim" collide --resume "$term" --set v=3 > "$work/err.txt" 2>&1; then fail "--resume with --set accepted"; fi
grep -q "config.toml" "$work/err.txt" || fail "unclear --resume error"
printf 'garbage' > "$term/checkpoint.bin"
status=0
"$dustsim" collide --resume "$term" > "$work/err.txt" 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "corrupt checkpoint: exit status $status, expected 2"
grep -q "not a dustsim checkpoint" "$work/err.txt" || fail "corrupt checkpoint: unclear message"
echo "resume tests passed"
