#!/usr/bin/env bash
# A table of bad inputs to the command line: each must exit with the expected
# status (2 for input errors, CLI11's own codes for malformed options) and a
# message naming the problem; none may crash.
# Usage: bad_inputs.sh DUSTSIM WORK_DIR
set -uo pipefail
dustsim=$1
work=$2
rm -rf "$work"
mkdir -p "$work/empty-run"
cd "$work"

# Files to feed in.
printf '%b' '[collision\nspeed = 3\n' > bad-syntax.toml
printf '%b' '[collision]\nspeed = "fast"\n' > bad-type.toml
printf '%b' '[colision]\nspeed = 3\n' > unknown-table.toml
printf '%b' '' > empty.grains
printf '%b' 'hello\n' > text.grains
printf '%b' '# dustsim-grains 1\n# {"kind":"state","n":1,"density":2000,"box":1e-4}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 nan 0 0 0 0 0 0 0 0\n' > nan.grains
printf '%b' '# dustsim-grains 1\n# {"kind":"state","n":1,"density":2000}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 0 0 0 0 0 0 0 0 0\n' > nobox.grains
printf '%b' '# dustsim-grains 1\n# {"kind":"state","n":2,"density":2000,"box":1e-4,"contact_law":"jkr-dt"}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 0 0 0 0 0 0 0 0 0\n1 0 7.6e-7 1.5e-6 0 0 0 0 0 0 0 0\n' > jkr-nocontacts.grains
printf '%b' '# dustsim-grains 1\n# {"kind":"state","n":2,"density":2000,"box":1e-4,"contact_law":"jkr-dt","contacts":[[0,7]]}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 0 0 0 0 0 0 0 0 0\n1 0 7.6e-7 1.5e-6 0 0 0 0 0 0 0 0\n' > jkr-badcontact.grains
printf '%b' '# dustsim-grains 1\n# {"kind":"state","n":2,"density":2000,"box":1e-4,"contact_law":"jkr-dt","contacts":[[0,1],[1,0]]}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 0 0 0 0 0 0 0 0 0\n1 0 7.6e-7 1.5e-6 0 0 0 0 0 0 0 0\n' > jkr-twice.grains
printf '%b' '[study]\nname = "x"\n[vary]\nv = 3\n' > bad-study.toml
printf '%b' '[study]\nname = "x"\n[vary]\nb = [0.0, 2.5]\n' > bad-study-value.toml
printf '%b' '[study]\nname = "x"\n[vary]\nv = [1.0]\n' > noquick-study.toml

count=0
failures=0
# check STATUS MESSAGE ARGS...
check() {
  local expected=$1 message=$2
  shift 2
  local output status=0
  output=$(timeout 60 "$dustsim" "$@" 2>&1) || status=$?
  count=$((count + 1))
  if [ "$status" -ne "$expected" ]; then
    echo "FAIL: dustsim $*: exit $status, expected $expected: $output"
    failures=$((failures + 1))
  elif [[ "$output" != *"$message"* ]]; then
    echo "FAIL: dustsim $*: message lacks '$message': $output"
    failures=$((failures + 1))
  fi
}

check 2 'material.youngs_modulus = -5: must be > 0' 'material' '--set' 'material.youngs_modulus=-5'
check 2 'material.poisson_ratio = 0.5: must be in [0, 0.5)' 'material' '--set' 'material.poisson_ratio=0.5'
check 2 'material.grain_radius = 0: must be > 0' 'material' '--set' 'material.grain_radius=0'
check 2 'material.density = nan: must be a finite number' 'material' '--set' 'material.density=nan'
check 2 'material.grain_radius_spread = 0.5: must be in [0, 0.3]' 'material' '--set' 'material.grain_radius_spread=0.5'
check 2 'model.contact = "hertz": must be "ringl2012" or "jkr-dt"' 'material' '--set' 'model.contact=hertz'
check 2 'model.contact = "jkr-dt": collision.cluster_kind = "compact" runs the "ringl2012" law only so far' 'grow' '--kind' 'compact' '--n' '200' '--phi' '0.3' '--set' 'model.contact=jkr-dt'
check 2 'model.adhesion = false: the jkr-dt law is adhesion itself' 'pair' '--v' '1' '--set' 'model.contact=jkr-dt' '--no-adhesion'
check 2 'material.grain_radius_spread = 0.1: grains of several radii are grown by collision.cluster_kind = "random" only' 'grow' '--kind' 'bpca' '--n' '50' '--set' 'material.grain_radius_spread=0.1'
check 2 'material.grain_radius_spread = 0.3: makes the smallest grains 3.59e-07 m' 'collide' '--set' 'material.grain_radius_spread=0.3' '--set' 'v=60' '--set' 'n=50'
check 2 'model.time_step = 0: must be > 0' 'collide' '--set' 'dt=0'
check 2 'model.time_step = 2e-09: must be <=' 'collide' '--set' 'dt=2e-9'
check 2 'model.friction_regularization = 2: must be in (0, 1)' 'material' '--set' 'model.friction_regularization=2'
check 2 'collision.speed = 0: must be > 0' 'collide' '--set' 'v=0'
check 2 'collision.impact_parameter = -0.1: must be in [0, 2)' 'collide' '--set' 'b=-0.1'
check 2 'collision.filling_factor = 0.74: must be in (0, 0.74)' 'collide' '--set' 'phi=0.74'
check 2 'collision.grains = 0: must be in [1, 1073741824]' 'collide' '--set' 'n=0'
check 2 'collision.cluster_kind = "dla": must be "random", "bpca", "bcca", "bam1", "bam2" or "compact"' 'grow' '--kind' 'dla'
check 2 'collision.grains = 100: BCCA (collision.cluster_kind = "bcca") needs N = 2^k grains, e.g. 64 or 128' 'grow' '--kind' 'bcca' '--n' '100'
check 2 'collision.cluster_radius = 1e-05: only collision.cluster_kind = "random" grows inside a fixed radius' 'grow' '--kind' 'bpca' '--radius' '1e-5'
check 2 'collision.filling_factor = 0.1: collision.cluster_kind = "compact" needs a filling factor' 'grow' '--kind' 'compact' '--n' '200' '--phi' '0.1'
check 2 'collision.duration = -1: must be > 0' 'collide' '--set' 't_end=-1'
# A box whose positions no longer resolve the equilibrium overlap (docs/robustness.md):
# at 1e6 m they round to 2.2e-10 m, 0.74 of delta_equ.
check 2 'collision.box = 1e+06: must be <= 136 m: positions near the box' 'collide' '--set' 'box=1e6' '--out' 'x'
check 2 'collision.box = 1e+06: must be <= 663 m' 'collide' '--preset' 'ice' '--set' 'box=1e6' '--out' 'x'
check 2 'collision.box = 1e-05: must be larger than 2 (r_a + r_b) + s = ' 'collide' '--set' 'box=1e-5' '--set' 'n=100' '--set' 'phi=0.17' '--out' 'x'
# Unequal partners (docs/collision.md, "Unequal partners", "Room to collide").
check 2 'collision.box = 5e-05: must be larger than 2 (r_a + r_b) + s = ' 'collide' '--set' 'box=5e-5' '--set' 'n=600' '--set' 'n_b=100' '--set' 'phi=0.16' '--out' 'x'
check 2 'the room these partners need to collide (bounding radii r_a = ' 'collide' '--set' 'box=5e-5' '--set' 'n=600' '--set' 'n_b=100' '--set' 'phi=0.16' '--out' 'x'
check 2 'collision.grains_b = 100: BCCA (collision.cluster_kind = "bcca") needs N = 2^k grains' 'collide' '--set' 'kind=bcca' '--set' 'n=128' '--set' 'n_b=100' '--out' 'x'
check 2 'collision.cluster_kind_b = "dla": must be "", "random", "bpca"' 'collide' '--set' 'kind_b=dla' '--out' 'x'
check 2 'collision.cluster_radius = 1e-05: must be 0 when the partners'"'"' grains differ' 'collide' '--set' 'n_b=100' '--set' 'radius=1e-5' '--out' 'x'
check 2 'collision.grains_b = 100: must be 0 with cluster files' 'collide' '--set' 'collision.cluster_a="a.grains"' '--set' 'collision.cluster_b="a.grains"' '--set' 'n_b=100' '--out' 'x'
check 2 'engine.threads = -2' 'collide' '--set' 'threads=-2'
check 2 'engine.skin = 0: must be > 0' 'collide' '--set' 'skin=0'
# Two-grain runs resolve their contacts as collisions must: at 1e9 m/s the grains
# would pass through each other within one 50 ps step.
check 2 'model.time_step = 5e-11: must be <=' 'pair' '--v' '1e9'
check 2 'model.time_step = 1e-09: must be <=' 'vfrag' '--set' 'dt=1e-9'
check 2 'output.thermo_every = 0: must be >= 1' 'collide' '--set' 'output.thermo_every=0'
check 2 'output.image_size = 5: must be in [16, 8192]' 'collide' '--set' 'output.image_size=5'
check 2 'did you mean collision.speed' 'collide' '--set' 'collision.sped=2'
check 2 'did you mean collision' 'collide' '--config' 'unknown-table.toml'
check 2 'collision.speed = '\''fast'\'': must be a number' 'collide' '--config' 'bad-type.toml'
check 2 'config file bad-syntax.toml = line' 'collide' '--config' 'bad-syntax.toml'
check 2 'expected key=value' 'collide' '--set' 'speed'
check 2 'not a valid TOML value' 'collide' '--set' 'v=[1,'
check 2 'must be an integer' 'collide' '--set' 'seed=1.5'
check 2 'collision.seed = -3: must be >= 0' 'collide' '--set' 'seed=-3'
check 2 "collision.seed = '18446744073709551616': is outside the integers a key holds, -2^63 to 2^63 - 1" 'collide' '--set' 'seed=18446744073709551616'
# Absurd costs are refused up front, with the estimate: a collision (the
# config's check, for every command), the v_frag search and the pair collision.
check 2 'model.time_step = 1e-30: gives a collision of 1.5e+25 steps' 'collide' '--set' 'dt=1e-30' '--out' 'absurd'
[ -e absurd ] && { echo "FAIL: a refused absurd run wrote $(ls absurd)"; failures=$((failures + 1)); }
check 2 'collision.grains = 100000000: gives a collision of 3e+05 steps' 'collide' '--set' 'n=100000000'
check 2 'model.time_step = 1e-14: gives the v_frag search up to 1.8e+09 steps' 'vfrag' '--set' 'dt=1e-14' '--set' 't_end=1e-6' '--set' 'run.stop_when_settled=false'
check 2 'model.time_step = 1e-15: gives the pair collision up to 1e+09 steps' 'pair' '--v' '1' '--set' 'dt=1e-15' '--set' 't_end=1e-7' '--set' 'run.stop_when_settled=false'
check 2 'give both cluster files or neither' 'collide' '--set' 'collision.cluster_b="a.grains"'
check 2 'material.preset = "basalt": must be "silica", "silica-printed" or "ice"' 'material' '--preset' 'basalt'
check 2 'material.preset = "granite": must be "silica", "silica-printed" or "ice"' 'collide' '--set' 'material.preset=granite'
# Ice keeping silica's 50 ps: its contacts at 5 m/s last 0.75 ns, so dt must be <= 37.7 ps.
check 2 'model.time_step = 5e-11: must be <= 3.77e-11 s' 'collide' '--preset' 'ice' '--set' 'dt=5e-11'
check 2 'material.surface_energy = -0.1: must be >= 0' 'material' '--preset' 'ice' '--set' 'material.surface_energy=-0.1'
check 2 'not a dustsim grain file' 'analyze' 'empty.grains'
check 2 'not a dustsim grain file' 'analyze' 'text.grains'
check 2 'column 4 is not finite' 'analyze' 'nan.grains'
check 2 'a state file needs a positive "box"' 'analyze' 'nobox.grains'
check 2 'a state of a law with contact history needs its formed contacts' 'analyze' 'jkr-nocontacts.grains'
check 2 'two different ids of the file' 'analyze' 'jkr-badcontact.grains'
check 2 'each contact once' 'analyze' 'jkr-twice.grains'
check 2 'is a state of contact_law "jkr-dt"' 'run' 'jkr-twice.grains'
check 2 'cannot be opened' 'grow' '--in' 'missing.grains'
check 2 'vary.v = 3: must be a non-empty array' 'sweep' 'bad-study.toml' '--out' 's1'
check 2 'collision.impact_parameter = 2.5' 'sweep' 'bad-study-value.toml' '--out' 's2'
check 2 'has no [quick] section' 'sweep' 'noquick-study.toml' '--quick' '--out' 's3'
check 2 'has no manifest.json' 'report' 'empty-run'
check 2 'study folder = empty-run: has no manifest.json' 'table' 'empty-run'
check 2 '--format = tsv: must be "csv" or "json"' 'table' 'empty-run' '--format' 'tsv'
check 2 'is not a run folder' 'collide' '--resume' 'empty-run'
check 2 '--steps = -1: must be >= 0' 'run' 'nan.grains' '--steps' '-1'
check 2 'impact offset must be in [0, 2 R)' 'pair' '--v' '1' '--b' '-1e-7'
check 109 'The following argument was not expected' 'pair' '--v' '1' '--bogus'
check 104 'Could not convert' 'pair' '--v' 'fast'
# Files and folders are what they claim: a folder or an empty file where a
# configuration, study or grain file belongs is an error naming the path.
mkdir -p a-folder
: > empty.toml
check 2 'config file a-folder = a folder: a TOML file is expected here' 'material' '--config' 'a-folder'
check 2 'config file empty.toml = an empty file' 'material' '--config' 'empty.toml'
check 2 'config file = missing.toml: does not exist' 'collide' '--config' 'missing.toml'
check 2 'config file a-folder = a folder' 'sweep' 'a-folder' '--out' 's4'
check 2 'config file empty.toml = an empty file' 'sweep' 'empty.toml' '--out' 's5'
check 2 'grain file a-folder = a folder' 'analyze' 'a-folder'
# export-lammps: what it cannot export, a folder that is not a run, files it would replace.
check 2 'model.contact = "jkr-dt": dustsim export-lammps (the pair style dustsim/ringl2012) runs the "ringl2012" law only' 'export-lammps' '--set' 'model.contact=jkr-dt' '--set' 'n=50' '--out' 'lmp-jkr'
check 2 '--run = a-folder: is not a run folder of `dustsim collide`: it has no config.toml' 'export-lammps' '--run' 'a-folder' '--out' 'lmp-none'
mkdir -p lmp-taken && echo keep > lmp-taken/in.collision
check 2 '--out = lmp-taken: already holds in.collision; choose another folder, or --overwrite' 'export-lammps' '--set' 'n=50' '--out' 'lmp-taken'
[ "$(cat lmp-taken/in.collision)" = keep ] || { echo "FAIL: export-lammps replaced lmp-taken/in.collision"; failures=$((failures + 1)); }
check 2 '--dump-every = -3: must be >= 0' 'export-lammps' '--set' 'n=50' '--out' 'lmp-dump' '--dump-every' '-3'
# No verdict without a collision: a run of zero steps is refused before anything is written.
check 2 'collision.duration = 1e-12: is less than half a time step' 'collide' '--set' 't_end=1e-12' '--set' 'run.stop_when_settled=false' '--out' 'zero'
[ -z "$(ls -A zero 2>/dev/null)" ] || { echo "FAIL: a refused zero-step run wrote $(ls zero)"; failures=$((failures + 1)); }

# A run folder holds one run: a second run into it is refused (the first's
# results kept) unless --overwrite removes the first's files.
tiny=(--set n=60 --set phi=0.15 --set v=1 --set t_end=1e-7 --set run.stop_when_settled=false
      --set output.pictures=false --set output.dumps=false --set checkpoint_every=1000 --quiet)
if ! "$dustsim" collide "${tiny[@]}" --out ow > /dev/null 2>&1; then
  echo "FAIL: the tiny run for the run-folder cases failed"
  failures=$((failures + 1))
fi
cp ow/results.json ow-results.json
check 2 "--out = ow: holds another run's files (checkpoint.bin, config.toml" 'collide' "${tiny[@]}" '--set' 'seed=3' '--out' 'ow'
cmp -s ow/results.json ow-results.json || { echo "FAIL: a refused run changed the folder's results.json"; failures=$((failures + 1)); }
check 2 '--overwrite do not apply' 'collide' '--resume' 'ow' '--overwrite'
check 2 'collision.speed = 3 (--set), 1 (config.toml)' 'collide' '--resume' 'ow' '--set' 'v=3'
# The clusters never met in this run: its outcome says so.
grep -q '"outcome": "no contact"' ow/results.json || { echo "FAIL: clusters that never touched: $(grep '"outcome"' ow/results.json)"; failures=$((failures + 1)); }
if ! "$dustsim" collide "${tiny[@]}" --set seed=3 --set checkpoint_every=0 --out ow --overwrite > /dev/null 2>&1 ||
   [ -e ow/checkpoint.bin ] || ! grep -q '"seed": 3' ow/results.json; then
  echo "FAIL: --overwrite did not replace the earlier run (its checkpoint.bin must go too)"
  failures=$((failures + 1))
fi

# A read-only folder: the run stops before its first step with the path
# named, and writes nothing. Root writes anywhere, so as root the run goes
# as the user nobody (setpriv, util-linux), from a copy of the binary in a
# folder under /tmp that any user can reach (the build tree may not be).
ro_root=$(mktemp -d)
chmod 755 "$ro_root"
cp "$dustsim" "$ro_root/dustsim"
mkdir "$ro_root/ro" && chmod 555 "$ro_root/ro"
as_user=()
[ "$(id -u)" -eq 0 ] && as_user=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
for out in ro ro/run; do
  count=$((count + 1))
  status=0
  output=$(cd "$ro_root" && "${as_user[@]}" ./dustsim collide "${tiny[@]}" --out "$out" 2>&1) || status=$?
  if [ "$status" -eq 0 ] || [[ "$output" != *"$out"*"Permission denied"* ]] || [ -n "$(ls -A "$ro_root/ro")" ]; then
    echo "FAIL: a read-only --out $out: exit $status: $output; left: $(ls -A "$ro_root/ro")"
    failures=$((failures + 1))
  fi
done
rm -rf "$ro_root"

# Every wait can be interrupted: growth and the two-grain searches stop on
# SIGINT / SIGTERM with exit 128 + signal and the message (a signal that came
# before the handlers were installed would kill with the same status but no
# message), and leave nothing written.
# interrupted SIGNAL STATUS MESSAGE ARGS...: starts dustsim ARGS, signals it after 2 s.
interrupted() {
  local signal=$1 expected=$2 message=$3
  shift 3
  count=$((count + 1))
  "$dustsim" "$@" > interrupted.out 2> interrupted.err &
  local pid=$! status=0
  sleep 2
  kill "-$signal" "$pid"
  wait "$pid" || status=$?
  if [ "$status" -ne "$expected" ] || ! grep -q "$message" interrupted.err; then
    echo "FAIL: dustsim $* with SIG$signal: exit $status (expected $expected): $(cat interrupted.err)"
    failures=$((failures + 1))
  fi
}
interrupted INT 130 'interrupted by signal 2 while growing a cluster' collide --set n=3000000 --out growing
[ -z "$(ls -A growing 2>/dev/null)" ] || { echo "FAIL: an interrupted growth left $(ls growing)"; failures=$((failures + 1)); }
interrupted TERM 143 'interrupted by signal 15 while growing a cluster' grow --n 3000000 --out grown.grains
[ -e grown.grains ] && { echo "FAIL: an interrupted grow wrote grown.grains"; failures=$((failures + 1)); }
interrupted INT 130 'interrupted by signal 2 while running a two-grain experiment' vfrag --set dt=1e-13
interrupted TERM 143 'interrupted by signal 15 while running a two-grain experiment' pair --v 0.01 --t-max 5e-5 --set dt=1e-13

echo "$count bad inputs, $failures failures"
[ "$failures" -eq 0 ]
