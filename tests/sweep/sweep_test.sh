#!/usr/bin/env bash
# End-to-end tests of `dustsim sweep` and `dustsim report` on a tiny study:
#  1. one process: every job finishes, the report and figures are written;
#  2. killed midway (SIGKILL) and rerun: finished jobs are skipped, the rest
#     redone, and the results equal those of the uninterrupted run;
#  3. two array tasks (--task-index/--task-count), and two MPI ranks where
#     mpirun exists: the same results as one process;
#  4. a job stopped midway (SIGKILL, and SIGTERM) continues from its
#     checkpoint on the rerun and ends with the uninterrupted run's state;
#  5. a second sweep of a folder leaves the job the first is running to it;
#  and a damaged results.json is named by report and table, and redone by sweep.
# Usage: sweep_test.sh DUSTSIM WORK_DIR SOURCE_DIR
set -euo pipefail
dustsim=$1
work=$2
src=$3
study="$src/tests/sweep/tiny-study.toml"
rm -rf "$work"
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# The outcome of every job of a study folder, one line per job, for comparison
# (final.grains holds the whole final state: identical runs give identical files).
fingerprint() {
  (cd "$1/jobs" && for d in */; do printf '%s %s\n' "$d" "$(cksum < "$d/final.grains")"; done)
}

# Finished jobs in a study folder.
count_done() { find "$1/jobs" -name results.json 2>/dev/null | wc -l; }

# 1. One process, with the report.
"$dustsim" sweep "$study" --out "$work/one" --parallel 2 --report > "$work/one.log"
[ "$(ls "$work/one/jobs" | wc -l)" -eq 8 ] || fail "expected 8 job folders"
for f in runs.csv by_vb.csv filling_bavg.csv fragments.csv tau.csv constants.json summary.md fig04_phase_diagram.png; do
  [ -s "$work/one/report/$f" ] || fail "report/$f missing"
done
[ "$(tail -n +2 "$work/one/report/runs.csv" | wc -l)" -eq 8 ] || fail "runs.csv should list 8 runs"
grep -q '"v_frag"' "$work/one/report/constants.json" || fail "constants.json lacks v_frag"
# Rerun: everything is skipped.
"$dustsim" sweep "$study" --out "$work/one" --json > "$work/rerun.json"
grep -q '"skipped": 8' "$work/rerun.json" || fail "a rerun of a finished study should skip all 8 jobs: $(cat "$work/rerun.json")"
expected=$(fingerprint "$work/one")

# 1b. A damaged results.json (garbage, empty, a field of the wrong type) is
# named by report and table (exit 2, unless --skip-damaged), and a sweep redoes that job.
for damage in garbage empty wrong-type; do
  cp -r "$work/one" "$work/damaged-$damage"
  job=$(ls "$work/damaged-$damage/jobs" | head -1)
  results="$work/damaged-$damage/jobs/$job/results.json"
  case $damage in
    garbage) printf 'not json {' > "$results" ;;
    empty) : > "$results" ;;
    wrong-type) sed -i 's/"n1": [0-9]*/"n1": "many"/' "$results" ;;
  esac
  for cmd in report table; do
    status=0
    "$dustsim" $cmd "$work/damaged-$damage" > "$work/damaged.log" 2>&1 || status=$?
    [ "$status" -eq 2 ] || fail "$cmd with a $damage results.json: exit $status, expected 2: $(cat "$work/damaged.log")"
    grep -q "jobs/$job/results.json" "$work/damaged.log" || fail "$cmd does not name the damaged file: $(cat "$work/damaged.log")"
  done
  "$dustsim" report "$work/damaged-$damage" --skip-damaged --no-figures > "$work/damaged.log" 2>&1 ||
    fail "report --skip-damaged: $(cat "$work/damaged.log")"
  grep -q "report of 7 finished jobs (of 8)" "$work/damaged.log" || fail "report --skip-damaged: $(cat "$work/damaged.log")"
  "$dustsim" sweep "$study" --out "$work/damaged-$damage" --json > "$work/damaged.json"
  grep -q '"ran": 1' "$work/damaged.json" || fail "the sweep should redo the job with the $damage results.json: $(cat "$work/damaged.json")"
  [ "$(fingerprint "$work/damaged-$damage")" = "$expected" ] || fail "the redone job differs from the uninterrupted run"
  "$dustsim" table "$work/damaged-$damage" > /dev/null || fail "table after the redo"
done

# 2. Kill midway, rerun.
"$dustsim" sweep "$study" --out "$work/killed" --parallel 1 > "$work/killed.log" &
pid=$!
for _ in $(seq 1 600); do
  [ "$(count_done "$work/killed")" -ge 2 ] && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
done_before=$(count_done "$work/killed")
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 8 ] || fail "the kill came too late or too early ($done_before jobs done)"
"$dustsim" sweep "$study" --out "$work/killed" --parallel 1 --json > "$work/resumed.json"
grep -q "\"skipped\": $done_before" "$work/resumed.json" || fail "resume should skip the $done_before finished jobs: $(cat "$work/resumed.json")"
[ "$(fingerprint "$work/killed")" = "$expected" ] || fail "resumed study differs from the uninterrupted one"

# 3. Two array tasks into one folder.
"$dustsim" sweep "$study" --out "$work/array" --task-index 0 --task-count 2 > /dev/null
"$dustsim" sweep "$study" --out "$work/array" --task-index 1 --task-count 2 > /dev/null
[ "$(fingerprint "$work/array")" = "$expected" ] || fail "two array tasks differ from one process"

# ... and two MPI ranks, where OpenMPI is installed.
if command -v mpirun > /dev/null; then
  mpirun --allow-run-as-root --oversubscribe -np 2 "$dustsim" sweep "$study" --out "$work/mpi" --parallel 1 > "$work/mpi.log"
  [ "$(fingerprint "$work/mpi")" = "$expected" ] || fail "two MPI ranks differ from one process"
  echo "MPI: two ranks match one process"
else
  echo "MPI: mpirun not found, skipped"
fi

# 4. A job stopped midway continues from its checkpoint.
resume_study="$src/tests/sweep/resume-study.toml"
"$dustsim" sweep "$resume_study" --out "$work/whole" --parallel 1 > /dev/null
whole=$(fingerprint "$work/whole")
grep -q '"resumed_from_step": 0' "$work/whole"/jobs/*/results.json || fail "an uninterrupted job should say resumed_from_step 0"
# Waits for the job's second checkpoint of at least step 4000 (or its end).
wait_for_checkpoint() {
  for _ in $(seq 1 1500); do
    [ -n "$(find "$1/jobs" -name results.json)" ] && return 0
    [ "$(tail -n 1 "$1"/jobs/*/timeseries.csv 2>/dev/null | cut -d, -f1)" -ge 4000 ] 2>/dev/null &&
      [ -f "$1"/jobs/*/checkpoint.bin ] && return 0
    sleep 0.02
  done
}
# KILL and TERM continue from the checkpoint (TERM's written at the signal);
# FAILED, a KILLed job marked failed (error.txt), starts again from scratch.
for sig in KILL TERM FAILED; do
  out="$work/stopped-$sig"
  "$dustsim" sweep "$resume_study" --out "$out" --parallel 1 > "$out.log" 2>&1 &
  pid=$!
  wait_for_checkpoint "$out"
  kill -s "${sig/FAILED/KILL}" "$pid" 2>/dev/null || true
  rc=0; wait "$pid" 2>/dev/null || rc=$?
  [ -z "$(find "$out/jobs" -name results.json)" ] || fail "SIG$sig came after the job ended; make resume-study.toml longer"
  [ ! -e "$out"/jobs/*/error.txt ] || fail "a job stopped by SIG$sig was marked failed: $(cat "$out"/jobs/*/error.txt)"
  if [ "$sig" = TERM ]; then
    [ "$rc" -eq 143 ] || fail "a sweep stopped by SIGTERM should exit 143, not $rc: $(cat "$out.log")"
    grep -q "the same command continues them" "$out.log" || fail "SIGTERM: no word on how to continue: $(cat "$out.log")"
  fi
  [ "$sig" = FAILED ] && echo "a failure" > "$(ls -d "$out"/jobs/*/)error.txt"
  "$dustsim" sweep "$resume_study" --out "$out" --parallel 1 > "$out.rerun.log"
  step=$(grep -o '"resumed_from_step": [0-9]*' "$out"/jobs/*/results.json | grep -o '[0-9]*$')
  if [ "$sig" = FAILED ]; then
    grep -q "started again: the earlier attempt failed" "$out.rerun.log" ||
      fail "a failed job should start again, saying why: $(cat "$out.rerun.log")"
    [ "$step" -eq 0 ] || fail "a failed job was continued from step $step"
  else
    grep -q "resumed at step" "$out.rerun.log" || fail "SIG$sig: the rerun did not continue from the checkpoint: $(cat "$out.rerun.log")"
    [ "$step" -gt 0 ] || fail "SIG$sig: results.json says resumed_from_step $step"
    grep -q '"resumed_from_code"' "$out"/jobs/*/results.json || fail "SIG$sig: results.json lacks resumed_from_code"
    # The whole cost counts the first attempt up to its checkpoint too.
    wall=$(grep -o '"wall_seconds": [0-9.e+-]*' "$out"/jobs/*/results.json | grep -o '[0-9.e+-]*$')
    all=$(grep -o '"wall_seconds_all_attempts": [0-9.e+-]*' "$out"/jobs/*/results.json | grep -o '[0-9.e+-]*$')
    awk -v w="$wall" -v a="$all" 'BEGIN { exit !(a > w && w > 0) }' ||
      fail "SIG$sig: wall_seconds_all_attempts $all should exceed this attempt's wall_seconds $wall"
  fi
  if [ "$sig" = TERM ]; then
    at=$(grep -o "stopped by signal 15 at step [0-9]*" "$out.log" | grep -o '[0-9]*$')
    [ "$at" = "$step" ] || fail "SIGTERM: stopped at step $at but continued from $step: no checkpoint at the signal"
  fi
  [ "$(fingerprint "$out")" = "$whole" ] || fail "SIG$sig: the continued job's final state differs from the uninterrupted one"
  cmp -s "$out"/jobs/*/timeseries.csv "$work/whole"/jobs/*/timeseries.csv ||
    fail "SIG$sig: the continued job's time series differs from the uninterrupted one"
done
echo "resume: jobs stopped by SIGKILL and SIGTERM continue from their checkpoints, a failed one starts again"

# A job whose folder is another job's (a config.toml that differs) starts again.
out="$work/foreign"
mkdir -p "$out/jobs"
cp -r "$work/stopped-KILL/manifest.json" "$out/"
job=$(ls "$work/whole/jobs")
cp -r "$work/whole/jobs/$job" "$out/jobs/"
rm "$out/jobs/$job/results.json"
sed -i 's/^speed = .*/speed = 6.0/' "$out/jobs/$job/config.toml"
grep -q '^speed = 6.0' "$out/jobs/$job/config.toml" || fail "test set-up: no speed key in config.toml"
[ -f "$out/jobs/$job/checkpoint.bin" ] || fail "test set-up: the finished job left no checkpoint.bin"
"$dustsim" sweep "$resume_study" --out "$out" --parallel 1 > "$out.log"
if grep -q "resumed at step" "$out.log"; then fail "a checkpoint of another configuration was continued"; fi
grep -q "started again: its config.toml is another job's" "$out.log" || fail "no word on why the job started again: $(cat "$out.log")"
[ "$(fingerprint "$out")" = "$whole" ] || fail "the job started again differs from the uninterrupted one"

# 5. Two sweeps of one folder: the second leaves the running job to the first.
out="$work/side-by-side"
"$dustsim" sweep "$resume_study" --out "$out" --parallel 1 > "$out.first.log" 2>&1 &
pid=$!
wait_for_checkpoint "$out"
"$dustsim" sweep "$resume_study" --out "$out" --parallel 1 --json > "$out.second.json"
[ -z "$(find "$out/jobs" -name results.json)" ] || fail "the first sweep ended before the second started; make resume-study.toml longer"
grep -q '"busy": 1' "$out.second.json" || fail "the second sweep should leave the running job to the first: $(cat "$out.second.json")"
grep -q '"ran": 0' "$out.second.json" || fail "the second sweep ran a job: $(cat "$out.second.json")"
wait "$pid" || fail "the first sweep failed beside the second: $(cat "$out.first.log")"
[ "$(fingerprint "$out")" = "$whole" ] || fail "a job run beside a second sweep differs from the uninterrupted one"
# With the first gone, its lock is free: a rerun finds the job finished.
"$dustsim" sweep "$resume_study" --out "$out" --json > "$out.third.json"
grep -q '"skipped": 1' "$out.third.json" || fail "a rerun after both should skip the finished job: $(cat "$out.third.json")"
echo "side by side: a second sweep leaves the running job to the first"

# A folder made for another study is refused.
if "$dustsim" sweep "$study" --quick --out "$work/one" > "$work/other.log" 2>&1; then fail "a foreign study folder was accepted"; fi
grep -q "holds a different study" "$work/other.log" || fail "unclear error for a foreign study folder"
echo "sweep tests passed"
