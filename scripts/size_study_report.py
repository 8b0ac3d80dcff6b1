#!/usr/bin/env python3
"""Writes docs/size-study.md and its figures from the kept runs of the size study.

Reads the kept folders of examples/ringl2012/size-n57000.toml and
size-n250000.toml (scripts/export_study.py ... --pictures) and, for N = 7200,
the as-run reproduction's central runs (b = 0), and writes:

- the page (default docs/size-study.md): each run's outcome, where it stopped
  and why, the filling factor against v for the three sizes (Fig. 8 of Ringl
  et al. 2012) with the velocity and value of maximum compaction and the width
  of the window within 0.01 of it, the pictures (Figs. 3 and 9) and the cost;
- fig08.png and fig09.png beside the kept runs (default docs/size-study/).

    /usr/bin/python3 scripts/size_study_report.py [--root docs/size-study] [--central docs/reproduction-as-run/reproduction-central] [--out docs/size-study.md]
"""
import argparse
import csv
import json
import os
import pathlib
import statistics
import sys

READINGS = {
    "largest_fragment": "largest fragment",
    "significant_fragments": "fragments of at least 1 % of 2N",
    "all_grains": "all grains",
}
MAIN_READING = "largest_fragment"
WINDOW = 0.01                    # width of the compaction window: within this of the maximum
LAST_WINDOW = 1e-5               # s: a census that changed this close to the end is flagged
FIG9_VELOCITIES = (3.0, 4.93, 10.0, 15.0)   # m/s, the reference's cut-aways at N = 250,000
PLANNED = {"size-n57000": 7, "size-n250000": 4}   # runs in each study file
STUDIES = tuple(PLANNED)


def read_run(job):
    r = json.loads((job / "results.json").read_text())
    collision = r["config"]["collision"]
    run = {
        "id": job.name,
        "folder": job,
        "n": int(collision["grains"]),
        "v": float(collision["speed"]),
        "b": float(collision["impact_parameter"]),
        "outcome": r["outcome"],
        "n1": r["n1"], "n2": r["n2"], "x": r["x"], "n_s": r["n_s"],
        "fragments": r["fragment_count"],
        "time": r["time"], "duration": float(collision["duration"]),
        "end_reason": r["end_reason"], "settled": r["settled"], "settled_time": r.get("settled_time"),
        "escaped": (r.get("escaped") or {}).get("fragments", 0),
        "readings": {k: r["filling_factor_readings"][k] for k in READINGS},
        "steps": r["steps"], "threads": r["threads"],
        "wall": r.get("wall_seconds_all_attempts") or r["wall_seconds"],
        "resumed": r.get("resumed_from_step", 0),
        "code": r["code"]["git"], "gamma": r["config"]["material"]["surface_energy"],
        "changed_late": census_changed_late(job / "settle.csv", r["time"]),
    }
    return run


def census_changed_late(settle_csv, t_end):
    """Whether the fragment census differed from its final value at any check in
    the last LAST_WINDOW of the run (None without a settle record)."""
    if not settle_csv.is_file():
        return None
    rows = list(csv.DictReader(settle_csv.open()))
    if not rows:
        return None
    final = rows[-1]["census"]
    return any(row["census"] != final for row in rows if float(row["time"]) >= t_end - LAST_WINDOW * (1 + 1e-9))


def runs_in(folder):
    return [read_run(j) for j in sorted(folder.glob("jobs/*")) if (j / "results.json").is_file()]


def by_velocity(runs, reading=MAIN_READING):
    out = {}
    for r in runs:
        out.setdefault(r["v"], []).append(r["readings"][reading])
    return dict(sorted(out.items()))


def compaction_window(phi):
    """Maximum of the mean filling factor over v, and the window of v in which
    the mean stays within WINDOW of it (linear between sampled velocities;
    None at a side where the curve does not fall that far inside the runs)."""
    if not phi:
        return None
    means = {v: statistics.fmean(x) for v, x in phi.items()}
    vs = list(means)
    k = max(range(len(vs)), key=lambda i: means[vs[i]])
    level = means[vs[k]] - WINDOW

    def edge(step):
        i = k
        while 0 <= i + step < len(vs):
            a, b = vs[i], vs[i + step]
            if means[b] < level:
                return a + (b - a) * (means[a] - level) / (means[a] - means[b])
            i += step
        return None

    low, high = edge(-1), edge(+1)
    return {"v": vs[k], "phi": means[vs[k]], "low": low, "high": high,
            "width": high - low if low is not None and high is not None else None,
            "at_edge": k in (0, len(vs) - 1)}


def f(x, digits=3):
    return "" if x is None else f"{x:.{digits}g}"


def run_table(runs):
    head = ("| N | v (m/s) | outcome | N1 | N2 | X | fragments | phi: largest, >= 1 %, all | stopped at (s) | why |"
            " census changed in the last 10 us | wall (s) | grain-steps/s |\n|" + "---|" * 13 + "\n")
    rows = []
    for r in sorted(runs, key=lambda r: (r["n"], r["v"])):
        why = "settled" if r["settled"] else ("cap " + f(r["duration"]) + " s" if r["end_reason"] == "t_end" else r["end_reason"])
        phi = ", ".join(f"{r['readings'][k]:.3f}" for k in READINGS)
        rate = 2 * r["n"] * r["steps"] / r["wall"] if r["wall"] else None
        rows.append(f"| {r['n']} | {r['v']:g} | {r['outcome']} | {r['n1']} | {r['n2']} | {r['x']:.3f} | {r['fragments']} | {phi} |"
                    f" {f(r['time'])} | {why} | {'yes' if r['changed_late'] else 'no' if r['changed_late'] is not None else '?'} |"
                    f" {r['wall']:.0f} | {f(rate)} |")
    return head + "\n".join(rows) + "\n"


def compaction_table(sizes):
    out = ("| N | reading | v of maximum (m/s) | phi at maximum | window within 0.01 (m/s) | width (m/s) |\n"
           "|---|---|---|---|---|---|\n")
    for n, runs in sizes.items():
        for key, name in READINGS.items():
            c = compaction_window(by_velocity(runs, key))
            if not c:
                continue
            edge = " (at the edge of the runs)" if c["at_edge"] else ""
            window = f"{f(c['low'])} to {f(c['high'])}".replace("None", "?")
            out += (f"| {n} | {name} | {c['v']:g}{edge} | {c['phi']:.3f} | {f(c['low']) or 'below the runs'} to "
                    f"{f(c['high']) or 'above the runs'} | {f(c['width']) or '-'} |\n")
    return out


def cost_table(sizes):
    out = ("| N | runs | median grain-steps/s of a run | median ns per grain-step | wall time, all runs (h) |\n"
           "|---|---|---|---|---|\n")
    for n, runs in sizes.items():
        rates = [2 * r["n"] * r["steps"] / r["wall"] for r in runs if r["wall"]]
        if not rates:
            continue
        rate = statistics.median(rates)
        out += f"| {n} | {len(rates)} | {rate:.3g} | {1e9 / rate:.1f} | {sum(r['wall'] for r in runs) / 3600:.1f} |\n"
    return out


def figure8(sizes, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for (n, runs), marker in zip(sizes.items(), "osD"):
        phi = by_velocity(runs)
        if not phi:
            continue
        vs = list(phi)
        mean = [statistics.fmean(phi[v]) for v in vs]
        low = [m - min(phi[v]) for m, v in zip(mean, vs)]
        high = [max(phi[v]) - m for m, v in zip(mean, vs)]
        seeds = max(len(x) for x in phi.values())
        label = f"N = {n}" + (f" ({seeds} seeds, range)" if seeds > 1 else "")
        ax.errorbar(vs, mean, yerr=[low, high], marker=marker, capsize=3, label=label)
    ax.set_xscale("log")
    ax.set_xlabel("v (m/s)")
    ax.set_ylabel("filling factor of the largest fragment")
    ax.set_title("Fig. 8: compaction against velocity and size, b = 0")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure9(runs, path):
    """The cut-aways by local filling factor of N = 250,000 at FIG9_VELOCITIES,
    side by side (those that have run)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    shown = [r for v in FIG9_VELOCITIES for r in runs if abs(r["v"] - v) < 1e-9 and (r["folder"] / "final-filling.png").is_file()]
    if not shown:
        return False
    fig, axes = plt.subplots(1, len(shown), figsize=(3.2 * len(shown), 3.6), squeeze=False)
    for ax, r in zip(axes[0], shown):
        ax.imshow(mpimg.imread(r["folder"] / "final-filling.png"))
        ax.set_title(f"{r['v']:g} m/s")
        ax.axis("off")
    fig.suptitle(f"Fig. 9: N = {shown[0]['n']}, cut-aways by local filling factor at the end")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def relative(path, start):
    return os.path.relpath(path, start).replace(os.sep, "/")


def page(sizes, big, root, out, has_fig9):
    here = out.parent
    status = "; ".join(f"{study}: {len(big[study])} of {planned} runs finished" for study, planned in PLANNED.items())
    codes = sorted({r["code"] for runs in big.values() for r in runs})
    gammas = sorted({r["gamma"] for runs in big.values() for r in runs})
    fig3 = [r for r in big["size-n57000"] if r["v"] == 1.0 and (r["folder"] / "final.png").is_file()]
    text = [
        "# The size study: 7200, 57,000 and 250,000 grains per cluster",
        "",
        "Generated by `/usr/bin/python3 scripts/size_study_report.py` from the kept runs in",
        f"`{relative(root, here)}/` and, for N = 7200, the as-run reproduction's central runs; do not edit by hand.",
        "",
        "Head-on collisions (b = 0) of two equal clusters grown as in the reproduction",
        "(docs/reproduction.md) at the reference's volume fraction, R = 28 um (N / 7200)^(1/3)",
        "= 28, 55.8 and 91.2 um, with the default material (the reference as run,",
        "docs/model.md): Figs. 3, 8 and 9 of Ringl et al. (2012). One seed per point at",
        "57,000 and 250,000 grains (the reference ran eight and five): these curves show",
        "trends with size, not the spread between clusters, which the 7200-grain runs'",
        "three seeds give.",
        "",
        "Study files: `examples/ringl2012/size-n57000.toml` (1, 3, 4.93, 7, 10, 15 and 20 m/s) and",
        "`size-n250000.toml` (4.93 and 10 m/s, then 3 and 15 m/s), run by the background queue",
        "(`scripts/background.sh`). **Open boundaries** (`collision.boundary = \"open\"`, a 1e-3 m box):",
        "the reference's periodic 5e-4 m box cannot hold two 250,000-grain clusters",
        "(`collision.box` refuses it: they need 2 (r_a + r_b) + s > 0.37 mm and fragments would",
        "come back through the faces at once) and gives 57,000-grain fragments little room; a",
        "fragment whose centre of mass leaves the open box is taken out and kept in the census.",
        "The 7200-grain runs are the periodic ones of the reproduction, as they are. Each run",
        "stops where its outcome settles or at its cap: the reference's 1e-4 s, and 2e-4 s at",
        "57,000 grains and 1 m/s (2R/v = 112 us only to meet through).",
        "",
        f"Status: {status}. Code: {', '.join(codes) or '-'}; surface energy {', '.join(f'{g:g}' for g in gammas) or '-'} J/m^2.",
        "",
        "## Runs",
        "",
        run_table([r for runs in big.values() for r in runs]) if any(big.values()) else "No run has finished yet.\n",
        "phi: the filling factor of the outcome in the three readings of results.json (docs/reproduction.md);",
        "\"census changed in the last 10 us\": a fragment census at a settle check in the run's last",
        "1e-5 s differs from its final one (the outcome may still have been changing at the cap).",
        "Wall time over all attempts; two runs share the machine's two cores, one thread each.",
        "",
        "## Fig. 8: compaction against velocity for three sizes",
        "",
    ]
    if any(sizes.values()):
        text += [f"![Fig. 8]({relative(root / 'fig08.png', here)})", "", compaction_table(sizes),
                 "The window is where the mean filling factor stays within 0.01 of its maximum, linear",
                 "between the sampled velocities; a side the runs do not reach is named.", ""]
    text += ["## Cost", "",
             "Estimated before the runs: at 2 x 57,000 grains 2.3e11 grain-steps a run to 1e-4 s, about",
             "2.6 hours of one core at ~2.5e7 grain-steps/s (5.2 hours at 1 m/s); at 2 x 250,000 1e12",
             "grain-steps, about 13 hours of one core at ~2.1e7 (the state streams from memory at this",
             "size, docs/performance.md): about 10.5 + 28 hours of the two-core machine, inside the 40",
             "hours the study may take. Should the first 250,000-grain run show more, 15 m/s is",
             "dropped first, then 3 m/s; 57,000 stays whole. Measured (one thread a run, two runs at once):", "",
             cost_table(sizes) if sizes else "No run yet.\n", "",
             "Profiled before the runs (2026-12-25, commit 6575796; perf cpu-clock samples and cachegrind",
             "with a 32 MB last-level cache, the state of the 4.93 m/s run just before contact against the",
             "2 x 7200 state of the settle check, one thread): the step's shares are the same at both sizes",
             "(the gather of touching pairs 34 % and 43 %, the law's lanes 15 % and 19 %, the scatter 10 %",
             "and 18 %, the integration 6 % and 8 %), and a grain-step costs 1.18 times as much at",
             "500,000 grains (5.13e7 against 6.04e7 grain-steps/s, queue paused). The difference is the",
             "gather's partner loads: about as many first-level misses a grain-step at both sizes (2.3",
             "against 1.9), but at 500,000 grains 1.4 a grain-step go to memory, none at 14,400; the",
             "gather already prefetches each partner 32 pairs ahead. Nothing else costs more than 5 % at",
             "that size: a settle check (the fragment census) costs about 9 steps, a thermo row 3, a",
             "checkpoint of 500,000 grains 35 and a neighbour-list build about 8, against intervals of",
             "20,000 steps (settle checks, thermo rows) and 10 minutes (checkpoints); growing the two",
             "clusters takes 24 s. From the central runs' whole-run rate (3.11e7 a run, two at once) and",
             "that factor, a 250,000-grain run to 1e-4 s takes about 1e12 / 2.6e7 s = 11 hours, the four",
             "about 21 hours of the machine, and the 57,000-grain runs about 9: some 30 hours, inside the",
             "budget.", ""]
    text += ["## Pictures", ""]
    if fig3:
        text += [f"Fig. 3: 2 x {fig3[0]['n']} grains at 1 m/s, the end, coloured by original cluster:",
                 "", f"![Fig. 3]({relative(fig3[0]['folder'] / 'final.png', here)})", ""]
    if has_fig9:
        text += [f"![Fig. 9]({relative(root / 'fig09.png', here)})", ""]
    if not fig3 and not has_fig9:
        text += ["None yet: the pictures come with the runs.", ""]
    return "\n".join(text)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=pathlib.Path, default=pathlib.Path("docs/size-study"),
                    help="the kept size-study folders (size-n57000/, size-n250000/); figures go here")
    ap.add_argument("--central", type=pathlib.Path, default=pathlib.Path("docs/reproduction-as-run/reproduction-central"),
                    help="the kept central runs of 2 x 7200 grains")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("docs/size-study.md"))
    args = ap.parse_args(argv)
    big = {study: runs_in(args.root / study) for study in STUDIES}
    central = [r for r in runs_in(args.central) if r["b"] == 0.0] if args.central.is_dir() else []
    if not central:
        print(f"size_study_report: no central runs in {args.central}", file=sys.stderr)
    sizes = {}
    for r in central + big["size-n57000"] + big["size-n250000"]:
        sizes.setdefault(r["n"], []).append(r)
    sizes = dict(sorted(sizes.items()))
    args.root.mkdir(parents=True, exist_ok=True)
    if sizes:
        figure8(sizes, args.root / "fig08.png")
    has_fig9 = figure9(big["size-n250000"], args.root / "fig09.png")
    args.out.write_text(page(sizes, big, args.root, args.out, has_fig9))
    print(f"{args.out}: {sum(len(r) for r in big.values())} size-study runs, {len(central)} central runs of 2 x 7200")


if __name__ == "__main__":
    main()
