#!/usr/bin/env bash
# The background queue: runs every unfinished study of the long computations
# in order, each resuming from its checkpoints, on one binary built at a fixed
# commit and kept outside the work tree, so later commits do not change a
# running study (docs/reproduction.md, "Running, keeping, regenerating").
#
#   scripts/background.sh            # start (or resume) the queue in the background
#   scripts/background.sh --status   # what is finished, running and left
#   scripts/background.sh --stop     # pause every run (SIGSTOP), e.g. for a benchmark
#   scripts/background.sh --cont     # let them go on (SIGCONT)
#   scripts/background.sh --foreground   # run the queue in this shell
#
# Runs, the binary and the log live in $DUSTSIM_RUNS (default: runs-bg next
# to the repository root). On a new machine the binary is built again from
# its commit, and a study whose folder is gone starts from its seeds. Keep
# each finished run's small files with scripts/export_study.py (the queue
# lists the commands under --status).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${DUSTSIM_RUNS:-$root/../runs-bg}"
mkdir -p "$runs"
runs="$(cd "$runs" && pwd)"

# The commit whose binary runs the queue: the one that made the material of
# the reference as run the default and records the filling-factor readings
# and v_sound in results.json (issue "as it was run").
binary_commit="$(cat "$root/examples/ringl2012/background-commit")"

# The studies, in order: examples/ringl2012/background-queue, one line each
# (study file, run folder under $runs, kept folder under docs/, options of
# export_study.py), read again
# after each study so that a study appended there runs without a restart.
queue_file="$root/examples/ringl2012/background-queue"
entries() { grep -v '^[[:space:]]*\(#\|$\)' "$queue_file"; }

binary="$runs/bin-$binary_commit/dustsim"
pidfile="$runs/queue.pid"

build_binary() {
  [ -x "$binary" ] && return 0
  local src="$runs/src-$binary_commit"
  echo "background: building $binary_commit into $binary"
  if [ ! -d "$src" ]; then
    git -C "$root" worktree prune
    git -C "$root" worktree add --detach "$src" "$binary_commit" > /dev/null
  fi
  (cd "$src" && cmake --preset release > /dev/null && cmake --build --preset release --target dustsim > /dev/null)
  mkdir -p "$(dirname "$binary")"
  cp "$src/build/release/dustsim" "$binary"
}

run_queue() {
  build_binary
  local i=1 study folder rest
  while read -r study folder rest < <(entries | sed -n "${i}p"); do
    i=$((i + 1))
    echo "background: $(date -u +%FT%TZ) $study -> $runs/$folder"
    nice -n 10 "$binary" sweep "$root/examples/ringl2012/$study.toml" --parallel 2 --out "$runs/$folder" ||
      echo "background: $study ended with status $?"
  done
  echo "background: $(date -u +%FT%TZ) queue done"
}

status() {
  local study folder kept keep_options
  while read -r study folder kept keep_options; do
    local dir="$runs/$folder" total=0 done=0
    if [ -f "$dir/manifest.json" ]; then
      total=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['jobs']))" "$dir/manifest.json")
      done=$(find "$dir/jobs" -name results.json 2> /dev/null | wc -l)
    fi
    echo "$study: $done of $total finished ($dir); keep: /usr/bin/python3 scripts/export_study.py $dir $kept${keep_options:+ $keep_options}"
  done < <(entries)
  if [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2> /dev/null; then
    echo "queue running (pid $(cat "$pidfile")); log $runs/queue.log"
  else
    echo "queue not running"
  fi
}

signal_runs() {
  [ -f "$pidfile" ] || { echo "queue not running"; return 0; }
  # The queue's process group: the shell, the sweep and its jobs.
  kill "-$1" -- "-$(cat "$pidfile")"
}

case "${1:-}" in
  --status) status ;;
  --stop) signal_runs STOP ;;
  --cont) signal_runs CONT ;;
  --foreground) run_queue ;;
  "")
    if [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2> /dev/null; then
      echo "background: already running (pid $(cat "$pidfile"))"
      exit 0
    fi
    setsid "$0" --foreground >> "$runs/queue.log" 2>&1 < /dev/null &
    echo $! > "$pidfile"
    echo "background: started (pid $!); log $runs/queue.log"
    ;;
  *) echo "usage: $0 [--status|--stop|--cont|--foreground]" >&2; exit 2 ;;
esac
