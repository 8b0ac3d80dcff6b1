#!/usr/bin/python3
"""Convert a dustsim grain file into a LAMMPS data file and input script.

    grains_to_lammps.py STATE.grains --data OUT.data --input OUT.in
        [--steps 2000] [--material-json M.json] [--binsize 4e-6]
        [--sort-every 1000] [--sort-binsize 4e-6] [--thermo 1000]
        [--rolling sds|none] [--twisting sds|marshall|none] [--no-adhesion]
        [--adhesion-style dmt|table|jkr]
        [--liggghts OUT.lig [--restitution E]] [--dump FILE --dump-every K]
        [--print-mapping]

The data file uses `atom_style sphere` (id type diameter density x y z, then a
Velocities section: id vx vy vz wx wy wz), type = origin + 1, positions folded
into the periodic box [0, box)^3.  The input script uses `pair_style granular`
with the DMT normal law, viscoelastic damping, a no-history tangential law and
SDS rolling (and SDS or Marshall twisting), or with --adhesion-style jkr the
closest LAMMPS law to dustsim's jkr-dt (JKR, Mindlin, SDS rolling and
twisting, all with contact history), with every coefficient derived from
the dustsim material (silica preset unless --material-json gives the output of
`dustsim material --json`).  The mapping, term by term, is in README.md next to
this file; `--print-mapping` prints the numbers as JSON.

Only the Python standard library is used.
"""

import argparse
import json
import math
import os
import sys

# silica preset (docs/model.md), used when no --material-json
SILICA = {
    "grain_radius": 0.76e-6,
    "density": 2000.0,
    "youngs_modulus": 54e9,
    "poisson_ratio": 0.17,
    "surface_energy": 0.05,
    "damping_time": 0.5e-9,
    "rolling_yield_distance": 1e-10,
    "friction_regularization": 0.1,
    "time_step": 50e-12,
}


def read_grains(path):
    """Return (metadata dict, list of rows) of a dustsim grain file."""
    with open(path, "r", encoding="ascii") as f:
        first = f.readline().strip()
        if first != "# dustsim-grains 1":
            sys.exit(f"{path}:1: not a dustsim grain file (got {first!r})")
        second = f.readline().strip()
        if not second.startswith("# {"):
            sys.exit(f"{path}:2: expected '# {{json metadata}}'")
        meta = json.loads(second[2:])
        third = f.readline().strip()
        cols = third.split(":", 1)[1].split() if ":" in third else []
        want = "id origin radius x y z vx vy vz wx wy wz".split()
        if cols != want:
            sys.exit(f"{path}:3: unexpected columns {cols}, want {want}")
        rows = []
        for lineno, line in enumerate(f, start=4):
            if not line.strip():
                continue
            p = line.split()
            if len(p) != 12:
                sys.exit(f"{path}:{lineno}: {len(p)} fields, want 12")
            rows.append((int(p[0]), int(p[1])) + tuple(float(v) for v in p[2:]))
    if "n" in meta and meta["n"] != len(rows):
        sys.exit(f"{path}: metadata says n = {meta['n']}, file has {len(rows)} rows")
    return meta, rows


def load_material(path):
    mat = dict(SILICA)
    if path:
        with open(path, "r", encoding="utf-8") as f:
            j = json.load(f)
        m = j.get("material", {})
        for k in ("grain_radius", "density", "youngs_modulus", "poisson_ratio",
                  "surface_energy", "damping_time", "rolling_yield_distance"):
            if k in m:
                mat[k] = float(m[k])
        md = j.get("model", {})
        for k in ("friction_regularization", "time_step"):
            if k in md:
                mat[k] = float(md[k])
    return mat


def mapping(mat, radius, density, dt, tangential_factor=0.5):
    """LAMMPS pair_granular coefficients that reproduce dustsim's law for two
    like grains of this radius and density.  Returns a dict (SI units)."""
    Y, nu = mat["youngs_modulus"], mat["poisson_ratio"]
    gamma, A = mat["surface_energy"], mat["damping_time"]
    xi, c = mat["rolling_yield_distance"], mat["friction_regularization"]
    R = radius
    R_red = R * R / (R + R)
    m = 4.0 / 3.0 * math.pi * R ** 3 * density
    I = 0.4 * m * R * R
    m_eff = m * m / (m + m)                 # LAMMPS meff (reduced mass)
    m_pair = 2.0 * m * m / (m + m)          # dustsim m_pair (= m)
    I_pair = 2.0 * I * I / (I + I)          # dustsim I_pair (= I)
    M = Y / (2.0 * (1.0 - nu * nu))         # dustsim reduced modulus
    G = Y / (2.0 * (1.0 + nu))
    f_adh = 4.0 * math.pi * R_red * gamma
    delta_equ = (9.0 * math.pi ** 2 * gamma ** 2 * R_red / M ** 2) ** (1.0 / 3.0)
    a_equ = math.sqrt(delta_equ * R_red)

    # normal: LAMMPS dmt: F = 4/3 E* a delta - 4 pi gamma R_red, with
    # E* = 1/((1-nu^2)/E + (1-nu^2)/E) = M: same law, cohesion = gamma.
    # damping viscoelastic: F_damp = eta_n0 * a * m_eff * d(delta)/dt;
    # dustsim: 4/3 M sqrt(R_red) sqrt(delta) A d(delta)/dt = 4/3 M a A d(delta)/dt
    eta_n0 = 4.0 / 3.0 * M * A / m_eff
    # tangential linear_nohistory: F_t = min(x_t * eta_n0 * a * m_eff |v_t|, mu Fn*)
    # with Fn* = |F_Hertz + F_pulloff|; dustsim: min(c m_pair/dt |v_t|, G pi a^2/2).
    # Both are matched at the equilibrium overlap (a = a_equ, Fn* = 2 f_adh), the
    # damping times tangential_factor (default 0.5: at the full value the
    # compacted state blows up in LAMMPS within ~160 steps, README.md).
    eta_t = c * m_pair / dt
    x_t = tangential_factor * eta_t / (eta_n0 * a_equ * m_eff)
    f_slide_equ = 0.5 * G * math.pi * a_equ ** 2
    mu_t = f_slide_equ / (2.0 * f_adh)
    # rolling sds: torque = R_red n x f_r, f_r = -k_R s - g_R R_red (w_rel x n),
    # capped at |f_r| <= mu_R Fn*; dustsim torque = -min(eta_r |w_r|, D_r).
    eta_r = c * I_pair / dt
    g_R = eta_r / R_red ** 2
    D_r = 2.0 * f_adh * xi
    mu_R = D_r / (R_red * 2.0 * f_adh)      # = xi / R_red
    k_R = D_r / R_red / xi                  # spring yields at rolling displacement xi
    # twisting sds: torque = -k_tw phi - g_tw w_tw, capped at mu_tw Fn*;
    # dustsim torque = -min(eta_tw |w_tw|, G a^3/(3 pi)).
    eta_tw = c * I_pair / dt
    D_t_equ = G * a_equ ** 3 / (3.0 * math.pi)
    mu_tw = D_t_equ / (2.0 * f_adh)
    I_red = I * I / (I + I)
    k_tw = eta_tw ** 2 / (4.0 * I_red)      # critically damped (no dustsim counterpart)
    # Marshall twisting (alternative): k_tw = 0.5 k_t a^2 = 0 (no tangential spring),
    # damping 0.5 x_t eta_n0 a m_eff a^2, cap 2/3 a mu_t Fn*.
    # "table" variant: hertz/material (no cohesion in pair granular) plus the
    # constant adhesion as a tabulated pair force (hybrid/overlay). Pair granular
    # then caps the friction with Fn* = |F_Hertz + F_damp|, = f_adh at rest at
    # delta_equ (not 2 f_adh as with DMT), so the friction coefficients double.
    mu_t_tab = f_slide_equ / f_adh
    mu_R_tab = D_r / (R_red * f_adh)
    mu_tw_tab = D_t_equ / f_adh
    marshall_damp_equ = 0.5 * tangential_factor * eta_t * a_equ ** 2
    marshall_cap_equ = 2.0 / 3.0 * a_equ * mu_t * 2.0 * f_adh
    # LIGGGHTS (pair gran model hertz tangential history cohesion sjkr
    # rolling_friction cdt): Hertz with Y* = M and a damping set by a constant
    # restitution; sjkr cohesion F = k_coh * pi/4 (4R^2 - d^2) (geometric
    # overlap-circle area, ~ pi R delta for like grains): k_coh from the resting
    # overlap, 4/3 M sqrt(R_red) delta_equ^1.5 = k_coh pi (R delta_equ - delta_equ^2/4).
    f_hertz_equ = 4.0 / 3.0 * M * math.sqrt(R_red) * delta_equ ** 1.5
    area_equ = math.pi / 4.0 * (4.0 * R * R - (2.0 * R - delta_equ) ** 2)
    k_coh = f_hertz_equ / area_equ
    # Coulomb cap mu F_n with F_n the Hertz (+ damping) force, cohesion left out
    # (tangential_reduce on); matched at delta_equ where F_Hertz = f_adh.
    lig_mu = f_slide_equ / f_hertz_equ
    # cdt rolling torque mu_r F_Hertz R_red (constant direction, no regularisation)
    lig_mu_r = D_r / (f_hertz_equ * R_red)
    # jkr-dt (docs/model.md, "The jkr-dt law"): JKR with Wada et al. (2007)'s
    # springs. LAMMPS jkr: F = 4 E* a^3 / (3 R) - 2 pi a^2 sqrt(4 gamma E* / (pi a)),
    # the same JKR law with gamma the surface energy (pull-off 3 pi gamma R_red).
    # Its springs yield where a Coulomb cap mu F_n0 is reached, F_n0 = |F_ne +
    # 2 F_pulloff| (= 2 F_c at rest): each cap matched to Wada's critical
    # displacement at equilibrium. Mindlin k_t = 8 G_eff a (NULL: from E, nu)
    # is Wada's k_s = 8 G* a0 at a = a0; no tangential, rolling or twisting
    # damping (Wada's springs have none); twisting sds with Wada's k_t.
    a0 = (9.0 * math.pi * gamma * R_red ** 2 / M) ** (1.0 / 3.0)
    f_c = 3.0 * math.pi * gamma * R_red
    g_star = G / (2.0 * (2.0 - nu))
    k_s = 8.0 * g_star * a0
    zeta_crit = (2.0 - nu) * a0 / (16.0 * math.pi)
    k_r = 4.0 * f_c / R_red
    k_t = 16.0 / 3.0 * (G / 2.0) * a0 ** 3
    phi_crit = 1.0 / (16.0 * math.pi)
    return {
        "jkr_equilibrium_radius": a0, "jkr_pull_off_force": f_c,
        "jkr_tangential_mu": k_s * zeta_crit / (2.0 * f_c),
        "jkr_rolling_k": k_r, "jkr_rolling_mu": k_r * xi / (2.0 * f_c),
        "jkr_twisting_k": k_t, "jkr_twisting_mu": k_t * phi_crit / (2.0 * f_c),
        "liggghts_cohesion_energy_density": k_coh,
        "liggghts_contact_area_equ": area_equ,
        "liggghts_coefficient_friction": lig_mu,
        "liggghts_coefficient_rolling_friction": lig_mu_r,
        "radius": R, "reduced_radius": R_red, "grain_mass": m, "m_eff": m_eff,
        "moment_of_inertia": I,
        "reduced_modulus": M, "shear_modulus": G, "adhesion_force": f_adh,
        "equilibrium_overlap": delta_equ, "contact_radius_equ": a_equ,
        "E": Y, "poisson": nu, "cohesion": gamma, "eta_n0": eta_n0,
        "eta_t": eta_t, "tangential_factor": tangential_factor, "tangential_xgammat": x_t, "tangential_mu": mu_t,
        "sliding_cap_equ": f_slide_equ,
        "eta_r": eta_r, "rolling_kR": k_R, "rolling_gammaR": g_R, "rolling_muR": mu_R,
        "rolling_cap": D_r,
        "table_tangential_mu": mu_t_tab, "table_rolling_muR": mu_R_tab,
        "table_twisting_mu": mu_tw_tab,
        "eta_tw": eta_tw, "twisting_k": k_tw, "twisting_gamma": eta_tw,
        "twisting_mu": mu_tw, "twisting_cap_equ": D_t_equ,
        "marshall_twist_damping_equ": marshall_damp_equ,
        "marshall_twist_cap_equ": marshall_cap_equ,
        "time_step": dt,
    }


def pair_coeff_line(mp, twisting="sds", adhesion=True, rolling="sds", normal="dmt"):
    """The pair_coeff line of pair granular. normal = "dmt" (cohesion inside
    pair granular) or "table" (hertz/material; adhesion from a table pair)."""
    coh = mp["cohesion"] if adhesion else 0.0
    if normal == "jkr":
        return (f"pair_coeff * * jkr {mp['E']:.17g} {mp['eta_n0']:.17g} {mp['poisson']:.17g} {coh:.17g} "
                f"damping viscoelastic tangential mindlin NULL 0 {mp['jkr_tangential_mu']:.17g} "
                f"rolling sds {mp['jkr_rolling_k']:.17g} 0 {mp['jkr_rolling_mu']:.17g} "
                f"twisting sds {mp['jkr_twisting_k']:.17g} 0 {mp['jkr_twisting_mu']:.17g}")
    if normal == "table":
        mu_t, mu_R, mu_tw = (mp["table_tangential_mu"], mp["table_rolling_muR"],
                             mp["table_twisting_mu"])
        s = (f"pair_coeff * * granular hertz/material {mp['E']:.17g} {mp['eta_n0']:.17g} "
             f"{mp['poisson']:.17g} damping viscoelastic ")
    else:
        mu_t, mu_R, mu_tw = mp["tangential_mu"], mp["rolling_muR"], mp["twisting_mu"]
        s = (f"pair_coeff * * dmt {mp['E']:.17g} {mp['eta_n0']:.17g} "
             f"{mp['poisson']:.17g} {coh:.17g} damping viscoelastic ")
    s += f"tangential linear_nohistory {mp['tangential_xgammat']:.17g} {mu_t:.17g} "
    if rolling == "sds":
        s += f"rolling sds {mp['rolling_kR']:.17g} {mp['rolling_gammaR']:.17g} {mu_R:.17g} "
    else:
        s += "rolling none "
    if twisting == "marshall":
        s += "twisting marshall"
    elif twisting == "none":
        s += "twisting none"
    else:
        s += f"twisting sds {mp['twisting_k']:.17g} {mp['twisting_gamma']:.17g} {mu_tw:.17g}"
    return s


def write_adhesion_table(path, mp, points=200):
    """Constant attraction f_adh for r < 2R: E(r) = f_adh (r - 2R), F = -f_adh,
    tabulated from 2R/1.5 (never reached) to the cutoff 2R."""
    rc = 2.0 * mp["radius"]
    rlo = rc / 1.5
    f_adh = mp["adhesion_force"]
    with open(path, "w", encoding="ascii") as f:
        f.write("# constant adhesion force of dustsim, written by grains_to_lammps.py\n\n")
        f.write(f"ADHESION\nN {points} R {rlo:.17g} {rc:.17g}\n\n")
        for i in range(points):
            r = rlo + (rc - rlo) * i / (points - 1)
            f.write(f"{i + 1} {r:.17g} {f_adh * (r - rc):.17g} {-f_adh:.17g}\n")
    return rc


def write_data(path, meta, rows, box):
    ntypes = max(1, max(r[1] for r in rows) + 1)
    with open(path, "w", encoding="ascii") as f:
        f.write(f"LAMMPS data file from a dustsim grain file (step {meta.get('step', 0)}, "
                f"time {meta.get('time', 0.0)!r} s)\n\n")
        f.write(f"{len(rows)} atoms\n{ntypes} atom types\n\n")
        f.write(f"0 {box!r} xlo xhi\n0 {box!r} ylo yhi\n0 {box!r} zlo zhi\n\n")
        f.write("Atoms # sphere\n\n")
        rho = float(meta.get("density", SILICA["density"]))
        for r in rows:
            gid, origin, rad = r[0], r[1], r[2]
            x = [c % box for c in r[3:6]]
            x = [0.0 if c >= box else c for c in x]   # c % box can round up to box
            f.write(f"{gid + 1} {origin + 1} {2.0 * rad!r} {rho!r} "
                    f"{x[0]!r} {x[1]!r} {x[2]!r}\n")
        f.write("\nVelocities\n\n")
        for r in rows:
            f.write(f"{r[0] + 1} " + " ".join(repr(v) for v in r[6:12]) + "\n")


def write_input(path, data_name, mp, args):
    L = []
    L.append("# LAMMPS input written by bench/lammps/grains_to_lammps.py")
    L.append("# dustsim model mapped onto pair_style granular; see bench/lammps/README.md")
    L.append("units si")
    L.append("dimension 3")
    L.append("boundary p p p")
    L.append("atom_style sphere")
    L.append("atom_modify map array")
    L.append("newton on")
    L.append("comm_modify vel yes")
    L.append(f"read_data {data_name}")
    L.append(f"atom_modify sort {args.sort_every} {args.sort_binsize:g}")
    if args.adhesion_style == "table" and not args.no_adhesion:
        table = os.path.splitext(path)[0] + ".table"
        rc = write_adhesion_table(table, mp)
        L.append("pair_style hybrid/overlay granular table linear 200")
        L.append(pair_coeff_line(mp, args.twisting, True, args.rolling, "table"))
        L.append(f"pair_coeff * * table {os.path.basename(table)} ADHESION {rc:.17g}")
    elif args.adhesion_style == "table":
        L.append("pair_style granular")
        L.append(pair_coeff_line(mp, args.twisting, False, args.rolling, "table")
                 .replace("pair_coeff * * granular ", "pair_coeff * * "))
    else:
        L.append("pair_style granular")
        L.append(pair_coeff_line(mp, args.twisting, not args.no_adhesion, args.rolling, args.adhesion_style))
    L.append(f"timestep {mp['time_step']:.17g}")
    L.append(f"neighbor {args.skin:g} bin")
    L.append(f"neigh_modify delay 0 every 1 check yes binsize {args.binsize:g}")
    L.append("fix integrate all nve/sphere")
    L.append("compute erot all erotate/sphere")
    L.append("thermo_style custom step time atoms ke c_erot")
    L.append("thermo_modify norm no")
    L.append(f"thermo {args.thermo}")
    if args.dump:
        L.append(f"dump d all custom {args.dump_every} {args.dump} id type x y z vx vy vz "
                 "omegax omegay omegaz")
        L.append("dump_modify d format float %.17g sort id")
    L.append(f"run {args.steps}")
    with open(path, "w", encoding="ascii") as f:
        f.write("\n".join(L) + "\n")


def write_liggghts_input(path, data_name, mp, args, restitution, ntypes):
    n = ntypes
    def pairs(v):
        return f"peratomtypepair {n} " + " ".join([f"{v:.17g}"] * (n * n))
    def types(v):
        return f"peratomtype " + " ".join([f"{v:.17g}"] * n)
    coh = mp["liggghts_cohesion_energy_density"] if not args.no_adhesion else 0.0
    L = [
        "# LIGGGHTS input written by bench/lammps/grains_to_lammps.py",
        "# closest LIGGGHTS model to dustsim's; see bench/lammps/README.md",
        "units si",
        "atom_style granular",
        "atom_modify map array",
        "boundary p p p",
        "newton off",
        "communicate single vel yes",
        "hard_particles yes",
        f"read_data {data_name}",
        f"atom_modify sort {args.sort_every} {args.sort_binsize:g}",
        f"neighbor {args.skin:g} bin",
        f"neigh_modify delay 0 every 1 check yes binsize {args.binsize:g}",
        f"fix m1 all property/global youngsModulus {types(mp['E'])}",
        f"fix m2 all property/global poissonsRatio {types(mp['poisson'])}",
        f"fix m3 all property/global coefficientRestitution {pairs(restitution)}",
        f"fix m4 all property/global coefficientFriction {pairs(mp['liggghts_coefficient_friction'])}",
        f"fix m5 all property/global cohesionEnergyDensity {pairs(coh)}",
        f"fix m6 all property/global coefficientRollingFriction "
        f"{pairs(mp['liggghts_coefficient_rolling_friction'])}",
        "pair_style gran model hertz tangential history cohesion sjkr "
        "rolling_friction cdt tangential_reduce on",
        "pair_coeff * *",
        f"timestep {mp['time_step']:.17g}",
        "fix integrate all nve/sphere",
        "compute erot all erotate/sphere",
        "thermo_style custom step time atoms ke c_erot",
        "thermo_modify norm no",
        f"thermo {args.thermo}",
    ]
    if args.dump:
        L.append(f"dump d all custom {args.dump_every} {args.dump} id type x y z vx vy vz "
                 "omegax omegay omegaz")
        L.append('dump_modify d sort id format "%d %d' + " %.17g" * 9 + '"')
    L.append(f"run {args.steps}")
    with open(path, "w", encoding="ascii") as f:
        f.write("\n".join(L) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("state", help="dustsim grain file")
    ap.add_argument("--data", help="LAMMPS data file to write")
    ap.add_argument("--input", help="LAMMPS input script to write")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--material-json", help="output of `dustsim material --json`")
    ap.add_argument("--binsize", type=float, default=4e-6, help="neighbour bin size [m]")
    ap.add_argument("--skin", type=float, default=0.2e-6, help="neighbour skin [m]")
    ap.add_argument("--sort-every", type=int, default=1000)
    ap.add_argument("--sort-binsize", type=float, default=4e-6)
    ap.add_argument("--thermo", type=int, default=1000)
    ap.add_argument("--twisting", choices=("sds", "marshall", "none"), default="sds",
                    help="twisting law (marshall gives NaN with linear_nohistory: README.md)")
    ap.add_argument("--rolling", choices=("sds", "none"), default="sds")
    ap.add_argument("--tangential-factor", type=float, default=0.5,
                    help="LAMMPS tangential damping over dustsim's eta_t at delta_equ "
                         "(default 0.5; 1 is unstable in LAMMPS on compacted states)")
    ap.add_argument("--adhesion-style", choices=("dmt", "table", "jkr"), default="dmt",
                    help="dmt: cohesion inside pair granular (DMT); table: hertz/material "
                         "plus a tabulated constant adhesion (pair_style hybrid/overlay); "
                         "jkr: the closest law to dustsim's jkr-dt (JKR, Mindlin, SDS rolling "
                         "and twisting, with history)")
    ap.add_argument("--no-adhesion", action="store_true", help="cohesion 0 (validation)")
    ap.add_argument("--dump", help="also dump the atoms to this file")
    ap.add_argument("--dump-every", type=int, default=1000)
    ap.add_argument("--liggghts", help="also write a LIGGGHTS input script (same data file)")
    ap.add_argument("--restitution", type=float, default=None,
                    help="LIGGGHTS coefficientRestitution (default: dustsim's at 1 m/s "
                         "without adhesion, 0.6798 for silica)")
    ap.add_argument("--print-mapping", action="store_true",
                    help="print the derived coefficients as JSON on stdout")
    args = ap.parse_args()

    meta, rows = read_grains(args.state)
    if not rows:
        sys.exit(f"{args.state}: no grains")
    mat = load_material(args.material_json)
    box = float(meta["box"])
    density = float(meta.get("density", mat["density"]))
    dt = float(meta.get("time_step", mat["time_step"]))
    radii = [r[2] for r in rows]
    radius = radii[0]
    if max(radii) - min(radii) > 1e-9 * radius:
        radius = sum(radii) / len(radii)
        print("warning: grains of unequal radius; the coefficients are matched "
              f"for the mean radius {radius:g} m", file=sys.stderr)
    mp = mapping(mat, radius, density, dt, args.tangential_factor)
    if args.data:
        write_data(args.data, meta, rows, box)
    if args.input:
        if not args.data:
            sys.exit("--input needs --data")
        rel = os.path.relpath(args.data, os.path.dirname(os.path.abspath(args.input)) or ".")
        write_input(args.input, rel, mp, args)
    if args.liggghts:
        if not args.data:
            sys.exit("--liggghts needs --data")
        rel = os.path.relpath(args.data, os.path.dirname(os.path.abspath(args.liggghts)) or ".")
        e = args.restitution if args.restitution is not None else 0.6798052559752232
        ntypes = max(1, max(r[1] for r in rows) + 1)
        write_liggghts_input(args.liggghts, rel, mp, args, e, ntypes)
    if args.print_mapping:
        mp["pair_coeff"] = pair_coeff_line(mp, args.twisting, not args.no_adhesion, args.rolling,
                                           args.adhesion_style)
        json.dump(mp, sys.stdout, indent=2)
        print()


if __name__ == "__main__":
    main()
