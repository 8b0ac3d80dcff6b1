#!/usr/bin/python3
"""The pair style dustsim/ringl2012 inside LAMMPS against dustsim's own engine.

    lammps_test.py DUSTSIM DUSTSIM_LAMMPS WORKDIR

1. The same physics: a 2 x 1000 collision run 1000 steps by `dustsim collide`,
   exported with `dustsim export-lammps --run` and run by dustsim-lammps at 1
   and 2 MPI ranks, must end in the same state and the same analysed outcome.
2. Two grains: the restitution at 1 m/s and the dimer's v_frag through LAMMPS
   against `dustsim pair` and `dustsim vfrag`.
3. Bad input gives LAMMPS's ERROR naming the problem and a non-zero exit: a
   bad pair_coeff, no `comm_modify vel yes`, an atom style without spins.

Tolerances. The two engines evaluate each pair with the same code
(src/contact/contact_model.hpp) but add a grain's contact forces in another
order, so the forces differ by round-off, ~1e-16 relative, from the first step.
Over 1000 steps of a collision that difference grows (linearly, and with the
contacts' chaos); 1e-10 of each quantity's scale (R for positions, the largest
speed and spin) leaves a factor of 1e5 over the round-off measured
(2e-15 relative, 2026-12-25), and is still seven or more orders below what a
missing or wrong term changes in 1000 steps.
"""

import json
import os
import shutil
import subprocess
import sys

import numpy as np

DUSTSIM, LAMMPS, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
REL = 1e-10
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(cmd, cwd=None, expect_ok=True):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if expect_ok and p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def mpirun(ranks, script, cwd, expect_ok=True):
    env_cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)]
    if os.geteuid() == 0:
        env_cmd.insert(1, "--allow-run-as-root")
    return run(env_cmd + [LAMMPS, "-in", script, "-log", "none"], cwd=cwd, expect_ok=expect_ok)


def read_grains(path):
    with open(path, encoding="ascii") as f:
        f.readline(), f.readline(), f.readline()
        a = np.loadtxt(f)
    return a[np.argsort(a[:, 0])]  # id origin radius x y z vx vy vz wx wy wz


def last_frame(path):
    frame = open(path, encoding="ascii").read().split("ITEM: TIMESTEP\n")[-1].splitlines()
    n = int(frame[2])
    cols = frame[7].split()[2:]
    a = np.array([[float(x) for x in line.split()] for line in frame[8:8 + n]])
    d = {c: a[:, k] for k, c in enumerate(cols)}
    order = np.argsort(d["id"])
    return int(frame[0]), {c: v[order] for c, v in d.items()}


def analyze(state, config):
    return json.loads(run([DUSTSIM, "analyze", state, "--config", config, "--json"]).stdout)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)

# 1. A collision in both engines.
ds = os.path.join(WORK, "dustsim-run")
run([DUSTSIM, "collide", "--set", "n=1000", "--set", "v=5", "--set", "t_end=5e-8", "--set",
     "run.settle_window=4e-8", "--set", "threads=1", "--set", "output.pictures=false", "--set",
     "output.dumps=false", "--out", ds, "--quiet"])
grains = read_grains(os.path.join(ds, "final.grains"))
R = grains[0, 2]
vmax, wmax = np.abs(grains[:, 6:9]).max(), np.abs(grains[:, 9:12]).max()
ds_outcome = analyze(os.path.join(ds, "final.grains"), os.path.join(ds, "config.toml"))
timeseries = np.genfromtxt(os.path.join(ds, "timeseries.csv"), delimiter=",", names=True)
ke_dustsim = timeseries["kinetic_translational"][-1]

for ranks in (1, 2):
    lmp = os.path.join(WORK, f"lammps-{ranks}")
    # 300 does not divide the 1000 steps: the script appends the last step as the dump's last frame.
    run([DUSTSIM, "export-lammps", "--run", ds, "--out", lmp, "--dump-every", "500" if ranks == 1 else "300"])
    out = mpirun(ranks, "in.collision", lmp).stdout
    step, d = last_frame(os.path.join(lmp, "trajectory.dump"))
    check(step == 1000 and len(d["id"]) == len(grains), f"{ranks} rank(s): the dump's last frame is step 1000 of all grains")
    check(np.array_equal(d["id"] - 1, grains[:, 0]) and np.array_equal(d["i_cluster"], grains[:, 1]),
          f"{ranks} rank(s): ids and origin clusters carried through")
    x = np.c_[d["xu"], d["yu"], d["zu"]]
    v = np.c_[d["vx"], d["vy"], d["vz"]]
    w = np.c_[d["omegax"], d["omegay"], d["omegaz"]]
    dx, dv, dw = (np.abs(x - grains[:, 3:6]).max(), np.abs(v - grains[:, 6:9]).max(),
                  np.abs(w - grains[:, 9:12]).max())
    print(f"     {ranks} rank(s): max |dx| {dx:.3g} m = {dx / R:.3g} R, max |dv| {dv:.3g} m/s "
          f"= {dv / vmax:.3g} v_max, max |dw| {dw:.3g} rad/s = {dw / wmax:.3g} w_max")
    check(dx <= REL * R and dv <= REL * vmax and dw <= REL * wmax,
          f"{ranks} rank(s): positions, velocities and spins after 1000 steps agree to {REL:g} of their scales")
    thermo = [line.split() for line in out.splitlines() if line.strip().startswith("1000 ")]
    ke = float(thermo[-1][2])
    check(abs(ke - ke_dustsim) <= 1e-8 * ke_dustsim,
          f"{ranks} rank(s): kinetic energy {ke:.10g} J against dustsim's {ke_dustsim:.10g} J (1e-8: printed digits)")
    lmp_outcome = analyze(os.path.join(lmp, "trajectory.dump"), os.path.join(lmp, "config.toml"))
    same = all(lmp_outcome[k] == ds_outcome[k] for k in ("outcome", "n1", "n2", "fragment_count", "contacts"))
    close = all(abs(lmp_outcome[k] - ds_outcome[k]) <= 1e-9 for k in ("n_s", "x", "filling_factor"))
    check(same and close, f"{ranks} rank(s): analysed outcome {lmp_outcome['outcome']}, "
          f"{lmp_outcome['fragment_count']} fragments, phi {lmp_outcome['filling_factor']:.4f}: as dustsim's")


# 2. Two grains.
def two_grain_input(folder, name, separation, speed, steps):
    """Two silica grains on the x axis `separation` apart, at -+speed/2."""
    mat = json.loads(run([DUSTSIM, "material", "--json"]).stdout)["material"]
    r, rho = mat["grain_radius"], mat["density"]
    c = 2.5e-5
    data = os.path.join(folder, name + ".data")
    with open(data, "w", encoding="ascii") as f:
        f.write(f"two grains\n\n2 atoms\n1 atom types\n\n0 5e-5 xlo xhi\n0 5e-5 ylo yhi\n0 5e-5 zlo zhi\n\n")
        f.write(f"Atoms # sphere\n\n1 1 {2 * r!r} {rho!r} {c - separation / 2!r} {c!r} {c!r}\n")
        f.write(f"2 1 {2 * r!r} {rho!r} {c + separation / 2!r} {c!r} {c!r}\n\n")
        f.write(f"Velocities\n\n1 {speed / 2!r} 0 0 0 0 0\n2 {-speed / 2!r} 0 0 0 0 0\n")
    with open(os.path.join(folder, name + ".in"), "w", encoding="ascii") as f:
        f.write(f"""units si
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
read_data {name}.data
pair_style dustsim/ringl2012 speed {max(abs(speed), 1.0)!r}
pair_coeff * * silica
neighbor 2e-7 bin
neigh_modify delay 0 every 1 check yes
timestep 5e-11
fix integrate all nve/sphere
variable dx equal x[2]-x[1]
variable dv equal vx[2]-vx[1]
run {steps}
print "RESULT ${{dx}} ${{dv}}"
""")
    out = mpirun(1, name + ".in", folder).stdout
    dx, dv = (float(t) for t in [l for l in out.splitlines() if l.startswith("RESULT")][-1].split()[1:])
    return dx, dv


pairs = os.path.join(WORK, "two-grain")
os.makedirs(pairs)
mat = json.loads(run([DUSTSIM, "material", "--json"]).stdout)
r = mat["material"]["grain_radius"]
e_dustsim = json.loads(run([DUSTSIM, "pair", "--v", "1", "--json"]).stdout)["restitution"]
_, dv = two_grain_input(pairs, "restitution", 2 * r * (1 + 1e-3), 1.0, 600)
check(abs(dv - e_dustsim) <= 1e-9, f"restitution at 1 m/s: {dv:.10f} in LAMMPS, {e_dustsim:.10f} in dustsim (1e-9)")

bracket = json.loads(run([DUSTSIM, "vfrag", "--json"]).stdout)["bracket"]
delta_equ = mat["equilibrium_overlap"]
below, _ = two_grain_input(pairs, "vfrag-below", 2 * r - delta_equ, -0.99 * bracket[0], 2000)
above, _ = two_grain_input(pairs, "vfrag-above", 2 * r - delta_equ, -1.01 * bracket[1], 2000)
check(below < 2 * r and above > 2 * r,
      f"v_frag: a resting dimer holds at 0.99 v_frag and splits at 1.01 v_frag in LAMMPS "
      f"(v_frag in [{bracket[0]:.5f}, {bracket[1]:.5f}] m/s by dustsim)")

# 3. Bad input: LAMMPS's ERROR naming the problem, non-zero exit.
lmp = os.path.join(WORK, "lammps-1")
script = open(os.path.join(lmp, "in.collision"), encoding="ascii").read()
bad = {
    "bad-coeff": (script.replace("pair_coeff      * * config.toml", "pair_coeff * * basalt"),
                  'material.preset = "basalt": must be "silica", "silica-printed" or "ice"'),
    "bad-coeff-key": (script.replace("pair_coeff      * * config.toml", "pair_coeff * * silica collision.speed=3"),
                      "collision.speed = 3: only material.* and model.* keys"),
    "no-ghost-velocities": (script.replace("comm_modify     vel yes", ""), "add `comm_modify vel yes`"),
    "no-spins": ("units si\natom_style atomic\nregion box block 0 1e-5 0 1e-5 0 1e-5\ncreate_box 1 box\n"
                 "create_atoms 1 single 5e-6 5e-6 5e-6\nmass 1 1e-15\ncomm_modify vel yes\n"
                 "pair_style dustsim/ringl2012\npair_coeff * * silica\nrun 1\n",
                 "needs per-atom radius, mass, omega and torque: use atom_style sphere"),
    "jkr-dt": (script.replace("pair_coeff      * * config.toml", "pair_coeff * * silica model.contact=jkr-dt"),
               'model.contact = "jkr-dt": pair dustsim/ringl2012 runs the "ringl2012" law only'),
    # Grains of 0.1 um: their contacts at 5 m/s last 4.4e-10 s, and dt = 5e-11 s is above a twentieth of
    # that (the check reads the atoms' smallest radius, not the preset's 0.76 um, for which dt passes).
    "small-grains": (script.replace("pair_style      dustsim",
                                    "set type * diameter 2e-7\nset type * density 2000\npair_style      dustsim"),
                     "model.time_step = 5e-11: must be <="),
}
for name, (text, message) in bad.items():
    with open(os.path.join(lmp, name + ".in"), "w", encoding="ascii") as f:
        f.write(text)
    p = mpirun(1, name + ".in", lmp, expect_ok=False)
    said = p.stdout + p.stderr
    check(p.returncode != 0 and "ERROR: pair dustsim/ringl2012" in said and message in said,
          f"{name}: exit {p.returncode}, ERROR naming it")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("all checks passed")
