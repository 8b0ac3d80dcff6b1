#!/usr/bin/env python3
"""ASE reads the snapshots of `dustsim collide` and `dustsim analyze`.

Run: ase_snapshots.py DUSTSIM WORK_DIR   (exit 0 = pass, 77 = ASE is not installed)

For a short collision in a periodic box and one in an open box, the final
snapshot's LAMMPS dump (format 'lammps-dump-text', read with units='si') and
extended XYZ (format 'extxyz') are read with ASE and compared with final.grains,
written from the same state: positions, velocities, the box and its
periodicity; the XYZ also gives the element symbol, masses, radii, ids, the
original cluster and the time. `dustsim analyze final.grains --out` must write
the same box and periodicity. Unit conversions (docs/collision.md, "Snapshots"):
the XYZ's numbers are SI and ASE keeps them as they are; the dump read with
units='si' is in ASE's units, Angstrom and Angstrom / (Angstrom sqrt(u/eV)),
divided by ase.units.m and ase.units.m / ase.units.s to get m and m/s back.
Tolerances: half a unit in the last printed digit, 0.5 * 10^(1 - d) relative
for d significant digits (9 for positions, the box, the XYZ's velocities,
masses, momenta and radii; 6 for the dump's velocities); ASE's velocities from
the XYZ are momenta / masses, two 9-digit numbers, so twice that.
"""

import json
import math
import os
import shutil
import subprocess
import sys

SKIP = 77  # ctest SKIP_RETURN_CODE

try:
    import numpy as np
    import ase.io
    import ase.units
except ImportError as missing:
    print(f"SKIP: ASE or NumPy is not installed ({missing})")
    sys.exit(SKIP)

SILICA_SYMBOL = "Si"  # the silica preset's element symbol (src/core/material.cpp)
XYZ_PROPERTIES = ("species:S:1:pos:R:3:velo:R:3:masses:R:1:momenta:R:3:radius:R:1:id:I:1:cluster:I:1:"
                  "fragment:I:1:phi:R:1")
RUN = ["--set", "n=150", "--set", "phi=0.17", "--set", "t_end=2e-7", "--set", "box=1e-4", "--set", "v=5",
       "--set", "seed=3", "--set", "run.stop_when_settled=false", "--set", "output.pictures=false",
       "--set", "output.dumps=true", "--quiet"]


def relative_bound(digits):
    """Half a unit in the last of `digits` significant digits, relative, with room for a few roundings."""
    return 0.5 * 10.0 ** (1 - digits) * (1 + 1e-6)


def check_close(what, got, want, rtol):
    got, want = np.asarray(got, float), np.asarray(want, float)
    if got.shape != want.shape:
        sys.exit(f"FAIL: {what}: shape {got.shape}, expected {want.shape}")
    excess = np.abs(got - want) - rtol * np.abs(want)
    if np.any(excess > 0):
        k = np.unravel_index(np.argmax(excess), excess.shape)
        sys.exit(f"FAIL: {what}: {got[k]!r} vs {want[k]!r} (relative bound {rtol:.3g})")


def check_equal(what, got, want):
    if not np.array_equal(np.asarray(got), np.asarray(want)):
        sys.exit(f"FAIL: {what}: {got!r}, expected {want!r}")


def read_grains(path):
    """The grain file: metadata and columns id origin radius x y z vx vy vz wx wy wz, in id order."""
    with open(path) as f:
        lines = f.read().splitlines()
    if not lines[0].startswith("# dustsim-grains "):
        sys.exit(f"FAIL: {path} is not a grain file")
    meta = json.loads(lines[1][2:])
    rows = np.array([[float(x) for x in line.split()] for line in lines[3:]])
    return meta, {"id": rows[:, 0].astype(int), "origin": rows[:, 1].astype(int), "radius": rows[:, 2],
                  "position": rows[:, 3:6], "velocity": rows[:, 6:9], "spin": rows[:, 9:12]}


def grain_masses(meta, grains):
    """m = 4/3 pi R^3 rho [kg]."""
    return 4.0 / 3.0 * math.pi * grains["radius"] ** 3 * meta["density"]


def check_box(what, atoms, side, periodic, to_si):
    check_close(f"{what}: cell", np.asarray(atoms.cell) / to_si, np.diag([side] * 3), relative_bound(9))
    check_equal(f"{what}: pbc", atoms.pbc, [periodic] * 3)


def check_dump(path, meta, grains):
    """ASE sorts the dump's rows by id, as the grain file is."""
    atoms = ase.io.read(path, format="lammps-dump-text", units="si")
    length, speed = ase.units.m, ase.units.m / ase.units.s
    check_equal(f"{path}: atoms", len(atoms), meta["n"])
    check_equal(f"{path}: type", atoms.numbers, grains["origin"] + 1)
    check_close(f"{path}: positions", atoms.positions / length, grains["position"], relative_bound(9))
    check_close(f"{path}: velocities", atoms.get_velocities() / speed, grains["velocity"], relative_bound(6))
    check_box(path, atoms, meta["box"], meta["periodic"], length)
    # The spin and mass columns, by name (LAMMPS's granular dump custom names),
    # read as text: rows in id order, as the grain file.
    with open(path) as f:
        lines = f.read().splitlines()
    head = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[head].split()[2:]
    table = np.array([[float(x) for x in line.split()] for line in lines[head + 1:]])
    table = table[np.argsort(table[:, names.index("id")])]
    omega = table[:, [names.index("omegax"), names.index("omegay"), names.index("omegaz")]]
    check_close(f"{path}: omegax/y/z", omega, grains["spin"], relative_bound(6))
    check_close(f"{path}: mass", table[:, names.index("mass")], grain_masses(meta, grains), relative_bound(9))


def check_xyz(path, meta, grains):
    with open(path) as f:
        header = [f.readline(), f.readline()]
    if f"Properties={XYZ_PROPERTIES} " not in header[1]:
        sys.exit(f"FAIL: {path}: the comment line lacks Properties={XYZ_PROPERTIES}: {header[1]}")
    atoms = ase.io.read(path, format="extxyz")
    check_equal(f"{path}: atoms", len(atoms), meta["n"])
    row = np.searchsorted(grains["id"], atoms.arrays["id"] - 1)  # the grain file row of each XYZ row
    check_equal(f"{path}: ids", grains["id"][row], atoms.arrays["id"] - 1)
    check_equal(f"{path}: symbols", atoms.get_chemical_symbols(), [SILICA_SYMBOL] * len(atoms))
    check_equal(f"{path}: cluster", atoms.arrays["cluster"], grains["origin"][row])
    digits9 = relative_bound(9)
    check_close(f"{path}: positions", atoms.positions, grains["position"][row], digits9)
    check_close(f"{path}: velo", atoms.arrays["velo"], grains["velocity"][row], digits9)
    check_close(f"{path}: velocities", atoms.get_velocities(), grains["velocity"][row], 2 * digits9)
    check_close(f"{path}: masses", atoms.get_masses(), grain_masses(meta, grains)[row], digits9)
    check_close(f"{path}: radius", atoms.arrays["radius"], grains["radius"][row], digits9)
    check_close(f"{path}: Time", atoms.info["Time"], meta["time"], digits9)
    check_box(path, atoms, meta["box"], meta["periodic"], 1.0)


def snapshot(folder, step, ext):
    path = os.path.join(folder, f"snapshot-{step:09d}.{ext}")
    if not os.path.exists(path):
        sys.exit(f"FAIL: {path} was not written")
    return path


def check_run(dustsim, work, boundary):
    run = os.path.join(work, boundary)
    subprocess.run([dustsim, "collide", *RUN, "--set", f"collision.boundary={boundary}", "--out", run], check=True,
                   stdout=subprocess.DEVNULL)
    meta, grains = read_grains(os.path.join(run, "final.grains"))
    check_equal(f"{run}/final.grains: periodic", meta["periodic"], boundary == "periodic")
    if not np.any(grains["velocity"]):
        sys.exit(f"FAIL: {run}: every grain is at rest; the velocity checks would test nothing")
    check_dump(snapshot(run, meta["step"], "dump"), meta, grains)
    check_xyz(snapshot(run, meta["step"], "xyz"), meta, grains)
    analysis = os.path.join(work, boundary + "-analysis")
    subprocess.run([dustsim, "analyze", os.path.join(run, "final.grains"), "--set", "output.pictures=false",
                    "--out", analysis], check=True, stdout=subprocess.DEVNULL)
    check_dump(snapshot(analysis, meta["step"], "dump"), meta, grains)
    check_xyz(snapshot(analysis, meta["step"], "xyz"), meta, grains)
    print(f"{boundary}: {meta['n']} grains at t = {meta['time']:.3g} s read back by ASE {ase.__version__}")


def check_trajectory(dustsim, work):
    """With snapshot times, trajectory.dump holds every snapshot as one
    frame, in step order: ASE reads each frame as the snapshot's own dump,
    and `dustsim analyze --frame` gives each frame's outcome as the
    snapshot's grain state would (the last frame: final.grains')."""
    run = os.path.join(work, "trajectory")
    subprocess.run([dustsim, "collide", *RUN, "--set", "output.snapshot_times=[5e-8, 1e-7]", "--out", run],
                   check=True, stdout=subprocess.DEVNULL)
    path = os.path.join(run, "trajectory.dump")
    frames = ase.io.read(path, index=":", format="lammps-dump-text", units="si")
    steps = [1000, 2000, 4000]  # 5e-8, 1e-7 and the end, 2e-7 s, at 5e-11 s
    check_equal(f"{path}: frames", len(frames), len(steps))
    for atoms, step in zip(frames, steps):
        alone = ase.io.read(snapshot(run, step, "dump"), format="lammps-dump-text", units="si")
        check_equal(f"{path}: frame at step {step}: positions", atoms.positions, alone.positions)
        check_equal(f"{path}: frame at step {step}: velocities", atoms.get_velocities(), alone.get_velocities())
    meta, grains = read_grains(os.path.join(run, "final.grains"))
    check_dump(snapshot(run, meta["step"], "dump"), meta, grains)

    def analysis(*args):
        done = subprocess.run([dustsim, "analyze", *args, "--json"], check=True, capture_output=True, text=True)
        return json.loads(done.stdout)
    last, final = analysis(path), analysis(os.path.join(run, "final.grains"))
    for key in ("n1", "n2", "contacts", "fragment_sizes"):
        check_equal(f"analyze {path} (last frame): {key}", last[key], final[key])
    first = analysis(path, "--frame", "0")
    check_equal(f"analyze {path} --frame 0: step", first["step"], steps[0])
    print(f"trajectory: {len(frames)} frames read back by ASE; the last frame analysed as final.grains is")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    dustsim, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for boundary in ("periodic", "open"):
        check_run(dustsim, work, boundary)
    check_trajectory(dustsim, work)


if __name__ == "__main__":
    main()
