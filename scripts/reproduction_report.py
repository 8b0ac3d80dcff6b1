#!/usr/bin/env python3
"""The reproduction's tables, figures and headline numbers (docs/reproduction.md),
regenerated from the kept study folders by one command.

Usage: /usr/bin/python3 scripts/reproduction_report.py [ROOT] [--dustsim PATH] [--no-figures]

ROOT (default docs/reproduction) holds the study folders that
scripts/export_study.py writes: reproduction-central, reproduction-peripheral,
reproduction-phase, reproduction-transitions, transitions-as-run-b0 and
reproduction-baverage (the periodic box) and
reproduction-open (open boundaries).
Any may be missing or hold only some of its runs. Writes into ROOT:

  report/       `dustsim report` of the periodic studies together (a job that two
                studies share, such as b = 0.8 R at 10 m/s, seed 1, counts once),
                with the figures of scripts/figures/make_figures.py (with
                --no-figures the tables are new and the figures already in
                report/, report-open/ and headline.png are left as they were)
  report-open/  the same for reproduction-open
  headline.png  filling factor and X against v at b = 0 and 0.8 R, each seed and
                the mean over seeds, the reference's values marked (README)
  summary.json  the headline numbers, each with its mean and standard deviation
  summary.md    over seeds, and the runs they rest on (each run's outcome,
                filling factor, settling time, wall time and code version)

Headline numbers (definitions in docs/reproduction.md, "What is compared"):
  - central collisions (b = 0): the velocity of maximum compaction, where the
    mean filling factor of the largest fragment over seeds is highest, and its
    value; also each seed's own maximum (its velocity and value);
  - the velocity where sticking turns into fragmentation at b = 0 and at
    b = 0.8 R: where the mean X = (N1 - N2) / 2N (the two largest fragments
    over the two clusters' grains) first falls below 0.15 going up in v,
    interpolated in log v between the velocities that every seed ran; also
    each seed's own crossing, over all of its runs;
  - tau, the fitted exponent of the fragment distribution (dustsim report's
    tau.csv, with its fit uncertainty) at Table 1's velocities, b = 0 and 0.8 R
    (the nearest velocity of the grid within 5 %);
  - periodic against open boundaries: N1, N2, fragments and X of the runs both
    hold (the same job ids, the same clusters and rotations).

Exit status: 0 on success, 1 if dustsim report or a figure fails, 2 on bad input.
"""

import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True

# transitions-as-run-b0, -b08: the as-run reproduction's own points near its
# transitions at b = 0 and 0.8 R (examples/ringl2012/transitions-as-run-b0.toml, -b08.toml).
PERIODIC = ["reproduction-central", "reproduction-peripheral", "reproduction-phase", "reproduction-transitions",
            "transitions-as-run-b0", "transitions-as-run-b08", "reproduction-baverage"]
OPEN = "reproduction-open"
FIGURES = ["figure1", "figure7"]  # the picture figures' runs (examples/ringl2012/figure1.toml, figure7.toml)
SURVIVOR_PURITY = 0.9  # a fragment "is" original cluster c when this share of its grains comes from c
TABLE1_VELOCITIES = [4.93, 10.0, 20.1, 35.0, 60.0, 85.0]  # m/s
B_AVERAGE_VELOCITIES = [2.0] + TABLE1_VELOCITIES[:2] + [17.0] + TABLE1_VELOCITIES[2:]  # m/s (part 6)
B_AVERAGE_B = [0.0, 0.2, 0.4, 0.6, 0.8, 0.9]  # b/R: the average's points, to 0.9 R (the reference's runs to R)
# The three readings of the reference's "global filling factor" (results.json
# filling_factor_readings, runs.csv): the mean local filling factor over the
# largest fragment, over the fragments of at least 1 % of 2N, over all grains.
FILLING_READINGS = {"filling_factor": "largest fragment",
                    "filling_factor_significant": "fragments of >= 1 % of 2N",
                    "filling_factor_all": "all grains"}
STICKING_X = 0.15  # X above which an outcome counts as sticking (docs/collision.md, "Outcome analysis")
REFERENCE = {
    "max_compaction_velocity": 4.4,  # m/s: 26 v_frag with v_frag = 0.17 m/s
    # "37.5 % compaction": read here as a relative rise of the filling factor;
    # it may instead be the filling factor itself, 0.375 (docs/reproduction.md).
    "max_compaction_increase": 0.375,
    "transition_velocity_b0": 17.0,  # m/s: about 100 v_frag
}


class BadInput(Exception):
    pass


def load_json(path):
    with open(path) as f:
        return json.load(f)


def study_folders(root, names):
    """The study folders among `names` that exist under root."""
    return [os.path.join(root, n) for n in names if os.path.isfile(os.path.join(root, n, "manifest.json"))]


def combine(folders, into):
    """A study folder at `into` whose jobs are the finished jobs of `folders`;
    a job id two folders share must hold the same configuration (the same run)."""
    manifests = [load_json(os.path.join(f, "manifest.json")) for f in folders]
    base = manifests[0].get("config_toml", "")
    for f, m in zip(folders, manifests):
        if m.get("config_toml", "") != base:
            raise BadInput(f"{f}: its shared settings differ from {folders[0]}'s; the studies cannot be combined")
    jobs, seen = [], {}
    os.makedirs(os.path.join(into, "jobs"))
    for f, m in zip(folders, manifests):
        for job in m["jobs"]:
            src = os.path.join(f, "jobs", job["id"])
            results = os.path.join(src, "results.json")
            if not os.path.isfile(results):
                continue
            config = load_json(results)["config"]
            if job["id"] in seen:
                if seen[job["id"]] != config:
                    raise BadInput(f"job {job['id']} appears in two studies with different configurations")
                continue
            seen[job["id"]] = config
            jobs.append(job)
            os.symlink(os.path.abspath(src), os.path.join(into, "jobs", job["id"]))
    manifest = dict(manifests[0])
    manifest["name"] = "reproduction"
    manifest["description"] = "combined: " + ", ".join(os.path.basename(f) for f in folders)
    manifest["jobs"] = jobs
    with open(os.path.join(into, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=2)
    return len(jobs)


def run_report(dustsim, study, out, figures):
    """dustsim report on `study`, its report folder copied to `out`, with figures."""
    subprocess.run([dustsim, "report", "--no-figures", study], check=True, stdout=subprocess.DEVNULL)
    report = os.path.join(study, "report")
    if figures:
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "figures", "make_figures.py")
        subprocess.run([sys.executable, script, report], check=True, stdout=subprocess.DEVNULL)
    elif os.path.isdir(out):
        # Without figures the tables are new and the figures already there
        # (make_figures.py's fig*.png and table1_* files, which dustsim report
        # does not write) are kept as they were (regenerate them without
        # --no-figures).
        for name in sorted(os.listdir(out)):
            if (name.endswith(".png") or name.startswith("table1_")) and not os.path.exists(os.path.join(report, name)):
                shutil.copy2(os.path.join(out, name), os.path.join(report, name))
    if os.path.isdir(out):
        shutil.rmtree(out)
    shutil.copytree(report, out)
    return out


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def spread(values):
    """Mean and standard deviation (n - 1; null for one value) of a list."""
    if not values:
        return None
    return {
        "mean": statistics.fmean(values),
        "sd": statistics.stdev(values) if len(values) > 1 else None,
        "n": len(values),
    }


def by_velocity(rows, b, column):
    """{v: [values over seeds]} of `column` at impact parameter b (within 1e-6)."""
    out = {}
    for r in rows:
        if abs(float(r["b"]) - b) < 1e-6:
            out.setdefault(float(r["v"]), []).append(float(r[column]))
    return dict(sorted(out.items()))


def seeds_of(rows, b):
    """{seed: {v: row}} at impact parameter b."""
    out = {}
    for r in rows:
        if abs(float(r["b"]) - b) < 1e-6:
            out.setdefault(int(r["seed"]), {})[float(r["v"])] = r
    return out


def maximum_compaction(rows, column="filling_factor"):
    """The velocity of the highest mean filling factor at b = 0 (in one of
    FILLING_READINGS), and each seed's own maximum."""
    rows = [r for r in rows if r.get(column) not in (None, "")]
    phi = by_velocity(rows, 0.0, column)
    if not phi:
        return None
    means = {v: statistics.fmean(x) for v, x in phi.items()}
    v_best = max(means, key=means.get)
    per_seed = []
    for seed, runs in sorted(seeds_of(rows, 0.0).items()):
        v = max(runs, key=lambda v: float(runs[v][column]))
        # A maximum at a seed's fastest run may only be where its runs stop.
        per_seed.append({"seed": seed, "v": v, "filling_factor": float(runs[v][column]),
                         "within_runs": v < max(runs)})
    inside = [s for s in per_seed if s["within_runs"]]
    return {
        "reading": FILLING_READINGS[column],
        "v": v_best,
        "filling_factor": spread(phi[v_best]),
        "seeds_at_v": len(phi[v_best]),
        "within_runs": v_best < max(phi),
        "seeds_maximum_v": spread([s["v"] for s in inside]),
        "seeds_maximum_filling_factor": spread([s["filling_factor"] for s in inside]),
        "per_seed": per_seed,
        "by_velocity": {f"{v:g}": spread(x) for v, x in phi.items()},
    }


def compaction_readings(rows):
    """maximum_compaction in each filling-factor reading that the runs record."""
    out = []
    for column in FILLING_READINGS:
        c = maximum_compaction(rows, column)
        if c:
            out.append({"column": column, **c})
    return out


def b_average(filling_bavg_rows, tau_rows, rows):
    """The reference's average over b (its eq. 17) at the part-6 velocities:
    dustsim report's area-weighted averages (filling_bavg.csv, tau.csv's "avg"
    rows: the trapezoid rule in b weighted by b, over the b values run, seeds
    pooled), with the b values each rests on; complete where they are all of
    B_AVERAGE_B (the reference's integral runs to R, this one to 0.9 R)."""
    out = []
    for v in B_AVERAGE_VELOCITIES:
        bs = sorted({float(r["b"]) for r in rows if abs(float(r["v"]) - v) < 1e-9})
        if not bs:
            continue
        phi = [r for r in filling_bavg_rows if abs(float(r["v"]) - v) < 1e-9]
        tau = [r for r in tau_rows if r["b"] == "avg" and abs(float(r["v"]) - v) < 1e-9]
        out.append({"v": v, "b": bs, "complete": all(any(abs(b - x) < 1e-9 for b in bs) for x in B_AVERAGE_B),
                    "filling_factor": float(phi[0]["filling_factor_mean"]) if phi else None,
                    "tau": optional_float(tau[0]["tau"]) if tau else None,
                    "tau_literal": optional_float(tau[0].get("tau_literal")) if tau else None})
    return out


def material_readings(rows):
    """{job: "as run" | "as printed" | ""}: each run's reading of the reference's
    silica, from its recorded material values (runs.csv's material_reading)."""
    return {r["job"]: r.get("material_reading", "") for r in rows}


def crossing(points):
    """Where x(v) first falls below STICKING_X going up in v, interpolated in log v;
    None if it never does or is below from the start."""
    points = sorted(points)
    if not points or points[0][1] <= STICKING_X:
        return None
    for (v0, x0), (v1, x1) in zip(points, points[1:]):
        if x1 <= STICKING_X < x0:
            t = (x0 - STICKING_X) / (x0 - x1)
            return math.exp(math.log(v0) + t * (math.log(v1) - math.log(v0)))
    return None


def transition(rows, b):
    x = by_velocity(rows, b, "x")
    if not x:
        return None
    # The mean X's crossing rests on the velocities that every seed ran: a
    # velocity that another study ran with fewer seeds (the phase diagram's
    # one seed at 0.8 R and 5 m/s, beside the peripheral study's three at
    # 4.93 m/s) would put one seed's X into a curve of means.
    most = max(len(vals) for vals in x.values())
    mean_x = [(v, statistics.fmean(vals)) for v, vals in x.items() if len(vals) == most]
    fewer = [v for v, vals in x.items() if len(vals) < most]
    per_seed = []
    for seed, runs in sorted(seeds_of(rows, b).items()):
        per_seed.append({"seed": seed, "v": crossing([(v, float(r["x"])) for v, r in runs.items()])})
    found = [s["v"] for s in per_seed if s["v"] is not None]
    # X = (N1 - N2) / 2N falls both when less survives and when the remnant
    # splits into two large pieces; N1 / 2N tells the two apart.
    n1, n = by_velocity(rows, b, "n1"), by_velocity(rows, b, "n")
    share = {v: [a / (2.0 * m) for a, m in zip(n1[v], n[v])] for v in n1}
    phi = by_velocity(rows, b, "filling_factor")
    return {
        "b": b,
        "v_of_mean": crossing(mean_x),
        "mean_over_seeds": most,
        "mean_leaves_out": fewer,
        "seeds": spread(found),
        "per_seed": per_seed,
        "x_by_velocity": {f"{v:g}": spread(vals) for v, vals in x.items()},
        "n1_share_by_velocity": {f"{v:g}": spread(vals) for v, vals in share.items()},
        "filling_by_velocity": {f"{v:g}": spread(vals) for v, vals in phi.items()},
    }


def optional_float(cell):
    """A CSV cell as a float, None where the report leaves it empty (or nan)."""
    return None if cell in (None, "", "nan") else float(cell)


def tau_table(tau_rows, tau_run_rows):
    """tau at Table 1's velocities: the pooled fit with its fit error, and the
    seeds' own fits (tau_runs.csv) with their mean and standard deviation
    (tau.csv's tau_seed_mean, tau_seed_sd)."""
    out = []
    for b in (0.0, 0.8):
        for v_ref in TABLE1_VELOCITIES:
            near = [r for r in tau_rows if r["b"] not in ("avg", "") and abs(float(r["b"]) - b) < 1e-6
                    and abs(float(r["v"]) / v_ref - 1.0) <= 0.05]
            near.sort(key=lambda r: abs(float(r["v"]) - v_ref))
            row = {"b": b, "v_table1": v_ref}
            if near and optional_float(near[0]["tau"]) is not None:
                r = near[0]
                err = r["tau_err"]  # empty for a fit over 2 bins
                row.update({"v": float(r["v"]), "tau": float(r["tau"]),
                            "tau_err": optional_float(err), "points": int(r["points"]),
                            "tau_literal": optional_float(r.get("tau_literal")),
                            "tau_literal_err": optional_float(r.get("tau_literal_err"))})
                if r.get("seed_fits") not in (None, "", "0"):
                    own = [x for x in tau_run_rows if x["n"] == r["n"] and float(x["v"]) == float(r["v"])
                           and abs(float(x["b"]) - b) < 1e-6 and optional_float(x["tau"]) is not None]
                    row["seeds"] = {"mean": float(r["tau_seed_mean"]), "sd": optional_float(r.get("tau_seed_sd")),
                                    "n": int(r["seed_fits"])}
                    row["per_seed"] = [{"seed": int(x["seed"]), "tau": float(x["tau"])}
                                       for x in sorted(own, key=lambda x: int(x["seed"]))]
            out.append(row)
    return out


def boundaries(periodic_rows, open_rows):
    """Periodic and open runs of the same job, side by side, by (v, b), over seeds."""
    periodic = {r["job"]: r for r in periodic_rows}
    pairs = {}
    for r in open_rows:
        p = periodic.get(r["job"])
        if p is None:
            continue
        pairs.setdefault((float(r["v"]), float(r["b"])), []).append((p, r))
    out = []
    for (v, b), runs in sorted(pairs.items()):
        row = {"v": v, "b": b, "runs": len(runs)}
        for key in ("n1", "n2", "fragment_count", "x"):
            row["periodic_" + key] = spread([float(p[key]) for p, _ in runs])
            row["open_" + key] = spread([float(o[key]) for _, o in runs])
        out.append(row)
    return out


def headline_figure(rows, summary, path):
    """docs/reproduction's headline figure (the README's): against v at b = 0
    and 0.8 R, (a) the filling factor of the largest fragment and (b) X, each
    seed a dot and the mean over seeds a line with the standard deviation as
    error bars; the reference's velocity of maximum compaction and its
    sticking-to-fragmentation velocity marked. Returns False (and writes
    nothing) without matplotlib or runs."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    if not rows:
        return False
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 7.2), sharex=True)
    for b, colour, label in ((0.0, "tab:blue", "b = 0"), (0.8, "tab:orange", "b = 0.8 R")):
        for ax, column in ((top, "filling_factor"), (bottom, "x")):
            values = by_velocity(rows, b, column)
            if not values:
                continue
            for v, x in values.items():
                ax.plot([v] * len(x), x, ".", color=colour, alpha=0.45, markersize=5)
            vs = list(values)
            means = [statistics.fmean(x) for x in values.values()]
            sds = [statistics.stdev(x) if len(x) > 1 else 0.0 for x in values.values()]
            ax.errorbar(vs, means, yerr=sds, color=colour, marker="o", markersize=4, capsize=3, label=label)
    initial = summary.get("initial_filling_factor")
    if initial:
        top.axhline(initial, color="0.5", linestyle="--", linewidth=1)
        top.annotate(f"initial clusters, {initial:.3f}", (0.02, initial), xycoords=("axes fraction", "data"),
                     xytext=(0, 3), textcoords="offset points", fontsize=8, color="0.35")
    v_max = REFERENCE["max_compaction_velocity"]
    top.axvline(v_max, color="0.3", linestyle=":", linewidth=1)
    top.annotate(f"reference: maximum compaction\n({100 * REFERENCE['max_compaction_increase']:.1f} %) at "
                 f"{v_max:g} m/s", (v_max, 0.2), xycoords=("data", "axes fraction"), xytext=(4, 0),
                 textcoords="offset points", fontsize=8, va="top", color="0.25")
    v_t = REFERENCE["transition_velocity_b0"]
    bottom.axhline(STICKING_X, color="0.5", linestyle="--", linewidth=1)
    bottom.annotate(f"X = {STICKING_X}: sticking above, fragmentation below", (0.02, STICKING_X),
                    xycoords=("axes fraction", "data"), xytext=(0, 3), textcoords="offset points", fontsize=8,
                    color="0.35")
    bottom.axvline(v_t, color="0.3", linestyle=":", linewidth=1)
    bottom.annotate(f"reference: sticking to\nfragmentation near {v_t:g} m/s (b = 0)", (v_t, 0.9),
                    xycoords=("data", "axes fraction"), xytext=(4, 0), textcoords="offset points", fontsize=8,
                    color="0.25")
    top.set_ylabel("filling factor of the largest fragment")
    bottom.set_ylabel("X = (N1 - N2) / 2N")
    bottom.set_xlabel("collision velocity v (m/s)")
    bottom.set_xscale("log")
    v_all = [float(r["v"]) for r in rows]
    bottom.set_xlim(min(0.8, 0.8 * min(v_all)), max(110.0, 1.25 * max(v_all)))
    ticks = [t for t in (1, 2, 5, 10, 20, 50, 100) if bottom.get_xlim()[0] <= t <= bottom.get_xlim()[1]]
    bottom.set_xticks(ticks)
    bottom.set_xticklabels([f"{t:g}" for t in ticks])
    bottom.set_ylim(-0.03, 1.05)
    # lower left, below the curves at 1-3 m/s (at the right the b = 0.8 R curve falls to 0.02)
    top.legend(loc="lower left", fontsize=8)
    shown = sum(1 for r in rows if min(abs(float(r["b"])), abs(float(r["b"]) - 0.8)) < 1e-6)
    top.set_title(f"Two clusters of {rows[0]['n']} grains, filling factor 0.205: {shown} collisions\n"
                  "(dots: single seeds; lines: mean and standard deviation over seeds)", fontsize=9)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)
    return True


def fmt(s, digits=4):
    if s is None:
        return "-"
    if s["sd"] is None:
        return f"{s['mean']:.{digits}g}"
    return f"{s['mean']:.{digits}g} +- {s['sd']:.2g}"


def progress(root):
    out = []
    for name in PERIODIC + [OPEN]:
        path = os.path.join(root, name, "manifest.json")
        if not os.path.isfile(path):
            out.append({"study": name, "jobs": None, "finished": 0})
            continue
        m = load_json(path)
        done = sum(os.path.isfile(os.path.join(root, name, "jobs", j["id"], "results.json")) for j in m["jobs"])
        out.append({"study": name, "jobs": len(m["jobs"]), "finished": done})
    return out


def kept_results(root, names):
    """(study, job, results.json) of every finished job of the study folders
    `names` under root, in (b, v, seed) order within each study."""
    for name in names:
        jobs = os.path.join(root, name, "jobs")
        if not os.path.isdir(jobs):
            continue
        for job in sorted(os.listdir(jobs), key=job_order):
            path = os.path.join(jobs, job, "results.json")
            if os.path.isfile(path):
                yield name, job, load_json(path)


def run_list(root, readings):
    """Every kept run of the studies, from its results.json: outcome, largest
    fragments, filling factor, when it settled, its cost, the code version
    that made it and its material's reading of the reference (`readings`)."""
    out = []
    for name, job, r in kept_results(root, PERIODIC + [OPEN]):
        out.append({"study": name, "job": job, "material": readings.get(job) or "other",
                    "outcome": r["outcome"], "x": r["x"], "n1": r["n1"],
                    "n2": r["n2"], "filling_factor": r["filling_factor"],
                    "settled_time": r.get("settled_time"), "end_reason": r.get("end_reason"),
                    "wall_seconds": (r["wall_seconds_all_attempts"]
                                     if r.get("wall_seconds_all_attempts") is not None else r.get("wall_seconds")),
                    "all_attempts": r.get("wall_seconds_all_attempts") is not None,
                    "resumed_from_step": r.get("resumed_from_step", 0),
                    "code": r.get("code", {}).get("git")})
    return out


def survivors(r):
    """For each original cluster c, the largest fragment with at least
    SURVIVOR_PURITY of its grains from c (the largest surviving piece of that
    cluster): its size, and its size over the cluster's grains."""
    sizes = [c["n"] for c in r.get("clusters", [])] or [r["config"]["collision"]["grains"]] * 2
    out = []
    for c, n in enumerate(sizes):
        best = None
        for f in r.get("large_fragments", []):
            mine = f["grains_from"][c] if c < len(f["grains_from"]) else 0
            if mine >= SURVIVOR_PURITY * f["size"] and (best is None or f["size"] > best["size"]):
                best = {"size": f["size"], "grains_from": f["grains_from"], "filling_factor": f["filling_factor"]}
        out.append({"cluster": c, "cluster_grains": n, "largest": best,
                    "fraction": best["size"] / n if best else 0.0})
    return out


def figure_runs(root):
    """The picture figures' runs (Figs. 1 and 7): outcome, the three largest
    fragments with the original cluster of their grains, each cluster's
    largest surviving piece."""
    out = []
    for name, job, r in kept_results(root, FIGURES):
        out.append({"study": name, "job": job, "outcome": r["outcome"], "x": r["x"], "n1": r["n1"],
                    "n2": r["n2"], "filling_factor": r["filling_factor"], "time": r["time"],
                    "largest_fragments": [{"size": f["size"], "grains_from": f["grains_from"]}
                                          for f in r.get("large_fragments", [])[:3]],
                    "survivors": survivors(r)})
    return out


def figures_markdown(runs):
    lines = ["", "## Figures 1 and 7", ""]
    if not runs:
        return lines + ["No figure runs kept yet."]
    lines += [f"Largest surviving piece of a cluster: its largest fragment with at least "
              f"{100 * SURVIVOR_PURITY:.0f} % of its grains from that cluster.", "",
              "| study | run | outcome | X | N1 | N2 | largest fragments (grains from A + B) | "
              "largest surviving piece of A, of B (share of its grains) | end |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        frags = ", ".join(f"{f['size']} ({' + '.join(str(g) for g in f['grains_from'])})"
                          for f in r["largest_fragments"])
        surv = ", ".join(f"{s['largest']['size']} ({100 * s['fraction']:.1f} %)" if s["largest"] else "none"
                         for s in r["survivors"])
        lines.append(f"| {r['study']} | {r['job']} | {r['outcome']} | {r['x']:.3f} | {r['n1']} | {r['n2']} | "
                     f"{frags} | {surv} | {1e6 * r['time']:.0f} us |")
    return lines


def job_order(job):
    """Job ids b<b>_n<n>_v<v>_s<seed> sorted by b, v, seed as numbers."""
    parts = dict((p[0], p[1:]) for p in job.split("_") if p)
    key = []
    for k in ("b", "n", "v", "s"):
        try:
            key.append(float(parts.get(k, "")))
        except ValueError:
            key.append(float("inf"))
    return key + [job]


def runs_markdown(runs):
    lines = ["", "## Runs", "",
             "Wall time: on one core, of every attempt that led to the result (a run continued from a checkpoint: "
             "its attempts up to that checkpoint and the last one; where the checkpoint did not record that time, "
             "only the last part).", "",
             "| study | run | material | outcome | X | N1 | N2 | filling factor | settled at | wall time | code |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        settled = (f"{1e6 * r['settled_time']:.0f} us" if r["settled_time"] is not None
                   else f"no ({r['end_reason']})")
        wall = f"{r['wall_seconds']:.0f} s" if r["wall_seconds"] is not None else "-"
        if r["resumed_from_step"]:
            wall += (f" (continued at step {r['resumed_from_step']})" if r["all_attempts"]
                     else f" (only the part from step {r['resumed_from_step']})")
        lines.append(f"| {r['study']} | {r['job']} | {r['material']} | {r['outcome']} | {r['x']:.3f} | {r['n1']} | "
                     f"{r['n2']} | {r['filling_factor']:.4f} | {settled} | {wall} | {r['code']} |")
    if not runs:
        lines.append("| - | - | - | - | - | - | - | - | - | - | - |")
    return lines


def readings_markdown(readings):
    """The maximum compaction at b = 0 in each filling-factor reading."""
    if not readings:
        return []
    lines = ["", "### In each reading of the reference's global filling factor", "",
             f"The reference: {100 * REFERENCE['max_compaction_increase']:.1f} % at "
             f"{REFERENCE['max_compaction_velocity']:g} m/s. Mean local filling factor (5 R_g spheres) over:", "",
             "| grains | v of the highest mean (m/s) | its filling factor | each seed's maximum: v (m/s) | its value |",
             "|---|---|---|---|---|"]
    for c in readings:
        lines.append(f"| {c['reading']} | {c['v']:g} | {fmt(c['filling_factor'])} | "
                     f"{fmt(c['seeds_maximum_v'], 3)} | {fmt(c['seeds_maximum_filling_factor'])} |")
    return lines


def b_average_markdown(rows):
    """The average over b (eq. 17 of the reference) at the part-6 velocities."""
    lines = ["", "## Averaged over b", ""]
    if not rows:
        return lines + ["No runs yet."]
    lines += ["The area-weighted average over the b values run (trapezoid rule in b weighted by b, seeds pooled; "
              "`dustsim report`'s filling_bavg.csv and tau.csv \"avg\" rows); complete where b = "
              + ", ".join(f"{b:g}" for b in B_AVERAGE_B) + " R all ran: the integral then runs to 0.9 R, the "
              "reference's to R.", "",
              "| v (m/s) | b/R run | complete | filling factor, largest fragment | tau | tau, literal reading |",
              "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['v']:g} | {', '.join(f'{b:g}' for b in r['b'])} | {'yes' if r['complete'] else 'no'} | "
                     + (f"{r['filling_factor']:.4f}" if r["filling_factor"] is not None else "-") + " | "
                     + (f"{r['tau']:.3f}" if r["tau"] is not None else "-") + " | "
                     + (f"{r['tau_literal']:.3f}" if r.get("tau_literal") is not None else "-") + " |")
    return lines


def headline(s):
    """The numbers the comparison sets side by side, as Markdown cells."""
    c = s.get("maximum_compaction_b0")
    cells = {
        "material": ", ".join(s.get("material_readings", [])) or "-",
        "max_v": f"{c['v']:g} m/s" if c else "-",
        "max_phi": fmt(c["filling_factor"]) if c else "-",
        "max_seeds_v": fmt(c["seeds_maximum_v"], 3) + " m/s" if c else "-",
    }
    for t in s.get("transitions", []):
        if t is None:
            continue
        key = f"transition_{t['b']:g}"
        cells[key] = (f"{t['v_of_mean']:.3g} m/s" if t["v_of_mean"] else "not crossed") + (
            f" (seeds {fmt(t['seeds'], 3)})" if t["seeds"] else "")
    for r in s.get("tau", []):
        if "tau" in r:
            cells[f"tau_{r['b']:g}_{r['v_table1']:g}"] = f"{r['tau']:.2f}"
    for c in s.get("compaction_readings_b0", []):
        cells[f"reading_{c['column']}"] = f"{fmt(c['filling_factor'], 3)} at {c['v']:g} m/s"
    return cells


def comparison_markdown(studies):
    """Two reproductions (ROOT, summary) side by side with the reference's statements."""
    cols = [(root, headline(s)) for root, s in studies]
    lines = ["# The reproduction under both readings of the reference", "",
             "Generated by `scripts/reproduction_report.py ROOT --compare OTHER` from the two folders' summary.json "
             "(docs/reproduction.md). Each run's reading (\"as run\": gamma = 0.025 J/m^2; \"as printed\": 0.05) "
             "is told from its recorded material values.", "",
             "| | reference | " + " | ".join(f"`{root}`" for root, _ in cols) + " |",
             "|---|---|" + "---|" * len(cols)]

    def row(label, ref, key):
        lines.append(f"| {label} | {ref} | " + " | ".join(c.get(key, "-") for _, c in cols) + " |")

    row("material", "-", "material")
    row("maximum compaction, b = 0: v", f"{REFERENCE['max_compaction_velocity']:g} m/s (26 v_frag)", "max_v")
    row("its filling factor (largest fragment)", f"{100 * REFERENCE['max_compaction_increase']:.1f} %", "max_phi")
    row("each seed's maximum at", "-", "max_seeds_v")
    for column, label in FILLING_READINGS.items():
        row(f"maximum, mean over {label}", "37.5 % at 4.4 m/s", f"reading_{column}")
    row("sticking to fragmentation, b = 0", f"near {REFERENCE['transition_velocity_b0']:g} m/s (100 v_frag)",
        "transition_0")
    row("sticking to fragmentation, b = 0.8 R", "-", "transition_0.8")
    for b in (0.0, 0.8):
        for v in TABLE1_VELOCITIES:
            row(f"tau, b = {b:g} R, {v:g} m/s", "Table 1", f"tau_{b:g}_{v:g}")
    return "\n".join(lines) + "\n"


def summary_markdown(s):
    lines = ["# The reproduction's headline numbers", "",
             "Generated by `scripts/reproduction_report.py` from the kept runs (docs/reproduction.md). "
             "Mean +- standard deviation over seeds; a value without a spread rests on one seed.", "",
             "| study | finished | of |", "|---|---|---|"]
    for p in s["progress"]:
        lines.append(f"| {p['study']} | {p['finished']} | {p['jobs'] if p['jobs'] is not None else '-'} |")
    c = s["maximum_compaction_b0"]
    lines += ["", "## Maximum compaction, b = 0", ""]
    if c:
        initial = s.get("initial_filling_factor")
        rise = (f" (initial {initial:.4f}: a rise of {100 * (c['filling_factor']['mean'] / initial - 1):.1f} %)"
                if initial else "")
        lines.append(f"Highest mean filling factor at v = {c['v']:g} m/s: {fmt(c['filling_factor'])}"
                     + rise + ("" if c["within_runs"] else " (the fastest run so far: the maximum may lie beyond)")
                     + "; each seed's own maximum at "
                     f"v = {fmt(c['seeds_maximum_v'], 3)} m/s, filling factor {fmt(c['seeds_maximum_filling_factor'])} "
                     f"(seeds with theirs below their fastest run: {sum(p['within_runs'] for p in c['per_seed'])} "
                     f"of {len(c['per_seed'])}). "
                     f"The reference: {100 * REFERENCE['max_compaction_increase']:.1f} % compaction at "
                     f"{REFERENCE['max_compaction_velocity']:g} m/s (a filling factor of "
                     f"{REFERENCE['max_compaction_increase']:.3f}, or a rise by that fraction: "
                     "docs/reproduction.md).")
        lines += ["", "| v (m/s) | filling factor | seeds |", "|---|---|---|"]
        for v, st in c["by_velocity"].items():
            lines.append(f"| {v} | {fmt(st)} | {st['n']} |")
    else:
        lines.append("No central runs yet.")
    lines += readings_markdown(s.get("compaction_readings_b0", []))
    lines += ["", "## Sticking to fragmentation", ""]
    for t in s["transitions"]:
        if t is None:
            continue
        crossed = t["seeds"]["n"] if t["seeds"] else 0
        lines.append(f"b/R = {t['b']:g}: mean X "
                     + (f"falls below {STICKING_X} at v = {t['v_of_mean']:.3g} m/s" if t["v_of_mean"]
                        else f"does not fall below {STICKING_X} within the runs")
                     + (f" (the velocities with all {t['mean_over_seeds']} seeds; left out: "
                        + ", ".join(f"{v:g}" for v in t["mean_leaves_out"]) + " m/s)"
                        if t["mean_leaves_out"] else "")
                     + (f"; each seed's own crossing {fmt(t['seeds'], 3)} m/s" if crossed else "")
                     + f" (seeds that cross within their runs: {crossed} of {len(t['per_seed'])}).")
        lines += ["", "| v (m/s) | X | N1/2N | filling factor, largest fragment | seeds |", "|---|---|---|---|---|"]
        for v, st in t["x_by_velocity"].items():
            lines.append(f"| {v} | {fmt(st, 3)} | {fmt(t['n1_share_by_velocity'][v], 3)} | "
                         f"{fmt(t['filling_by_velocity'][v], 3)} | {st['n']} |")
        lines.append("")
    lines += [f"The reference: near {REFERENCE['transition_velocity_b0']:g} m/s at b = 0.", "",
              "## Fragment-size exponent tau (Table 1 velocities)", "",
              "tau: the fit of the seeds' pooled distribution, with its fit error and the bins fitted; beside it "
              "the fits of each seed's own distribution (tau_runs.csv), their mean +- standard deviation, "
              "and each in seed order.", "",
              "| b/R | v Table 1 (m/s) | v run (m/s) | tau | fit error | points | seeds' own fits | each seed "
              "| tau, literal reading |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in s["tau"]:
        if "tau" in r:
            own = r.get("seeds")
            literal = r.get("tau_literal")
            lines.append(f"| {r['b']:g} | {r['v_table1']:g} | {r['v']:g} | {r['tau']:.3f} | "
                         + (f"{r['tau_err']:.3f}" if r["tau_err"] is not None else f"- ({r['points']} bins: no error)")
                         + f" | {r['points']} | "
                         + (f"{fmt(own, 3)} ({own['n']})" if own else "-") + " | "
                         + (", ".join(f"{x['tau']:.2f}" for x in r.get("per_seed", [])) or "-") + " | "
                         + (f"{literal:.3f}" if literal is not None else "-") + " |")
        else:
            lines.append(f"| {r['b']:g} | {r['v_table1']:g} | - | - | - | - | - | - | - |")
    lines += ["", "tau, literal reading: the fit of F(n), the number of fragments of each size n = 1..100, "
              "normalised to F(1) = 1, sizes without fragments left out, least squares in log-log (tau.csv's "
              "tau_literal; docs/reproduction.md)."]
    lines += b_average_markdown(s.get("b_average", []))
    lines += ["", "## Periodic against open boundaries", ""]
    if s["boundaries"]:
        lines += ["| v (m/s) | b/R | runs | N1 periodic | N1 open | N2 periodic | N2 open | fragments periodic | fragments open | X periodic | X open |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in s["boundaries"]:
            lines.append(f"| {r['v']:g} | {r['b']:g} | {r['runs']} | " + " | ".join(
                fmt(r[f"{side}_{k}"], 4 if k != "x" else 3) for k in ("n1", "n2", "fragment_count", "x")
                for side in ("periodic", "open")) + " |")
    else:
        lines.append("No pair of periodic and open runs yet.")
    lines += figures_markdown(s["figures"])
    lines += runs_markdown(s["runs"])
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description="The reproduction's report from the kept study folders.")
    parser.add_argument("root", nargs="?", default="docs/reproduction")
    parser.add_argument("--dustsim", default="build/release/dustsim")
    parser.add_argument("--no-figures", action="store_true")
    parser.add_argument("--compare", metavar="OTHER_ROOT",
                        help="another reproduction's folder (its summary.json): both side by side in ROOT/comparison.md")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.root):
        print(f"reproduction_report: no folder {args.root}", file=sys.stderr)
        return 2
    if not os.access(args.dustsim, os.X_OK):
        print(f"reproduction_report: {args.dustsim} is not an executable dustsim (build it, or give --dustsim)",
              file=sys.stderr)
        return 2
    periodic = study_folders(args.root, PERIODIC)
    summary = {"progress": progress(args.root), "reference": REFERENCE, "sticking_x": STICKING_X}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            rows, open_rows, tau_rows, tau_run_rows, bavg_rows = [], [], [], [], []
            if periodic:
                combined = os.path.join(tmp, "combined")
                if combine(periodic, combined):
                    report = run_report(args.dustsim, combined, os.path.join(args.root, "report"),
                                        not args.no_figures)
                    rows = read_csv(os.path.join(report, "runs.csv"))
                    tau_rows = read_csv(os.path.join(report, "tau.csv"))
                    tau_run_rows = read_csv(os.path.join(report, "tau_runs.csv"))
                    bavg_rows = read_csv(os.path.join(report, "filling_bavg.csv"))
                    constants = load_json(os.path.join(report, "constants.json"))
                    summary["v_frag"] = {"unit": constants.get("v_frag"), "source": constants.get("v_frag_source"),
                                         "reference": constants.get("v_frag_reference", 0.17)}
                    summary["initial_filling_factor"] = constants.get("initial_filling_factor")
            if study_folders(args.root, [OPEN]):
                single = os.path.join(tmp, "open")
                if combine(study_folders(args.root, [OPEN]), single):
                    report = run_report(args.dustsim, single, os.path.join(args.root, "report-open"),
                                        not args.no_figures)
                    open_rows = read_csv(os.path.join(report, "runs.csv"))
    except BadInput as e:
        print(f"reproduction_report: {e}", file=sys.stderr)
        return 2
    except subprocess.CalledProcessError as e:
        print(f"reproduction_report: {' '.join(e.cmd)} failed with status {e.returncode}", file=sys.stderr)
        return 1
    readings = {**material_readings(rows), **material_readings(open_rows)}
    summary["material_readings"] = sorted({r or "other" for r in readings.values()})
    summary["maximum_compaction_b0"] = maximum_compaction(rows)
    summary["compaction_readings_b0"] = compaction_readings(rows)
    summary["transitions"] = [transition(rows, 0.0), transition(rows, 0.8)]
    summary["tau"] = tau_table(tau_rows, tau_run_rows)
    summary["b_average"] = b_average(bavg_rows, tau_rows, rows)
    summary["boundaries"] = boundaries(rows, open_rows)
    summary["runs"] = run_list(args.root, readings)
    summary["figures"] = figure_runs(args.root)
    if not args.no_figures:
        headline_figure(rows, summary, os.path.join(args.root, "headline.png"))
    with open(os.path.join(args.root, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    with open(os.path.join(args.root, "summary.md"), "w") as f:
        f.write(summary_markdown(summary))
    if args.compare:
        other = os.path.join(args.compare, "summary.json")
        if not os.path.isfile(other):
            print(f"reproduction_report: no {other} (run this script on {args.compare} first)", file=sys.stderr)
            return 2
        with open(os.path.join(args.root, "comparison.md"), "w") as f:
            f.write(comparison_markdown([(args.root, summary), (args.compare, load_json(other))]))
    print(f"reproduction_report: {len(rows)} periodic and {len(open_rows)} open runs; "
          f"{os.path.join(args.root, 'summary.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
