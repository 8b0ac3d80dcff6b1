#!/usr/bin/env bash
# Both install routes (docs/python.md, "Getting it"), each checked the same
# way: `cmake --install` into a temporary prefix, and the wheel of
# pyproject.toml (python3 -m build --no-isolation, from this build folder)
# installed by python3 -m installer under a temporary root, where it lands
# in usr/local/<python dir>, the folder `cmake --install` uses with its
# default prefix /usr/local. Then, from an unrelated folder and with nothing
# of the repository on the path: the installed package imports, knows its
# version from its metadata, runs the installed program, grows two clusters
# as arrays and collides them, runs a tiny study and builds its outcome
# table; the installed examples' table script runs against it.
# Usage: install_test.sh BUILD_DIR PYTHON_DIR_IN_PREFIX SOURCE_DIR WORK_DIR
set -euo pipefail
build=$(cd "$1" && pwd) python_dir=$2 source=$3 work=$4
rm -rf "$work"
mkdir -p "$work"

# Checks the package and program installed under prefix $1.
check_prefix() {
prefix=$1
echo "== the package and program under $prefix"
rm -rf "$work/elsewhere"
mkdir -p "$work/elsewhere"
[ -x "$prefix/bin/dustsim" ] || { echo "FAIL: no $prefix/bin/dustsim"; exit 1; }
for f in __init__.py interpolate.py names.py programs.py progress.py runs.py _paths.py py.typed _dustsim.pyi; do
  [ -e "$prefix/$python_dir/dustsim/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
cp "$source/tests/sweep/tiny-study.toml" "$work/elsewhere/study.toml"
cp "$source/examples/python/sticking_table.py" "$work/elsewhere/"
cd "$work/elsewhere"
# Nothing of the build or source tree on any path: Debian's python3, the prefix's package.
env -i HOME="${HOME:-/tmp}" PATH=/usr/bin:/bin PYTHONPATH="$prefix/$python_dir" MPLBACKEND=Agg /usr/bin/python3 - "$prefix" <<'PY'
import importlib.metadata
import os
import sys
import warnings

import dustsim

prefix = sys.argv[1]
failures = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)

check(dustsim.__file__.startswith(prefix), f"the package is the installed one ({dustsim.__file__})")
check(importlib.metadata.version("dustsim") == dustsim.__version__,
      f"importlib.metadata.version: {importlib.metadata.version('dustsim')}")
check(os.path.samefile(dustsim.executable(), os.path.join(prefix, "bin", "dustsim")),
      f"executable() is the installed program ({dustsim.executable()})")
a, b = dustsim.grow(grains=60, filling_factor=0.15, seed=1), dustsim.grow(grains=60, filling_factor=0.15, seed=2)
check(a["positions"].shape == (60, 3), "grow: two clusters as arrays")
with warnings.catch_warnings():
    warnings.simplefilter("ignore", dustsim.UnsettledWarning)
    r = dustsim.collide({"collision": {"duration": 1e-7}, "output": {"pictures": False}}, out="run",
                        clusters=(a, b))
check(r["steps"] == 2000 and r["grains"] == 120 and os.path.exists("run/results.json"),
      "collide: the two arrays collided, the run folder here")
summary = dustsim.sweep("study.toml", out="study", parallel=2)
check(summary["failed"] == 0 and summary["ran"] == summary["jobs"], f"sweep: {summary}")
table = dustsim.table("study")
check(table["schema_version"] == 5 and table["runs"] == summary["jobs"], "table: the study's outcome table")
# The interpolating reader on it: at a sampled point the row's value, between
# two speeds in log v, and no extrapolation.
row = [r for r in table["rows"] if r["speed"] == 5.0 and r["impact_parameter"] == 0.0][0]
check(dustsim.outcome_at(table, "m1_fraction_mean", speed=5.0, impact_parameter=0.0) == row["m1_fraction_mean"],
      "outcome_at: a sampled point gives its row's value")
mid = dustsim.outcome_at(table, "m1_fraction_mean", speed=(5.0 * 40.0) ** 0.5)
ends = [r["m1_fraction_mean"] for r in table["rows"] if r["averaged_over_b"] and r["speed"] in (5.0, 40.0)]
check(abs(mid - sum(ends) / 2) < 1e-12, f"outcome_at: the geometric mean speed gives the mean of its ends ({mid})")
try:
    dustsim.outcome_at(table, "m1_fraction_mean", speed=80.0)
    check(False, "outcome_at beyond the sampled speeds raises")
except ValueError as e:
    check("does not extrapolate" in str(e), f"outcome_at refuses to extrapolate ({e})")
try:
    dustsim.table("no-such-study")
    check(False, "table of a missing folder raises")
except dustsim.InputError as e:
    check("no-such-study" in str(e), f"table: the program's error as InputError ({e})")
sys.exit(1 if failures else 0)
PY
env -i HOME="${HOME:-/tmp}" PATH=/usr/bin:/bin PYTHONPATH="$prefix/$python_dir" MPLBACKEND=Agg \
  /usr/bin/python3 sticking_table.py study --png sticking.png > sticking.log
[ -s sticking.png ] || { echo "FAIL: sticking_table.py wrote no plot: $(cat sticking.log)"; exit 1; }
cd "$work"
}

# Route 1: cmake --install.
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
check_prefix "$work/prefix"

# Route 2: the wheel, built from this build folder, installed under a root.
(cd "$source" && DUSTSIM_CMAKE_BUILD_DIR="$build" /usr/bin/python3 -m build --no-isolation --wheel \
  --outdir "$work/dist" > "$work/wheel.log" 2>&1) || { echo "FAIL: the wheel: $(tail -n 20 "$work/wheel.log")"; exit 1; }
/usr/bin/python3 -m installer --destdir "$work/root" "$work"/dist/dustsim-*.whl
[ -d "$work/root/usr/local/$python_dir/dustsim" ] ||
  { echo "FAIL: the wheel's package is not in usr/local/$python_dir: $(cd "$work/root" && find . -name __init__.py)"; exit 1; }
diff <(cd "$work/prefix/$python_dir/dustsim" && find . -type f | grep -v __pycache__ | sort) \
     <(cd "$work/root/usr/local/$python_dir/dustsim" && find . -type f | grep -v __pycache__ | sort) ||
  { echo "FAIL: the two routes install different package files"; exit 1; }
check_prefix "$work/root/usr/local"
echo "install test passed: cmake --install and the wheel"
