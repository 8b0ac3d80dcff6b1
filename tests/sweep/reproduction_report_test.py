#!/usr/bin/env python3
"""scripts/reproduction_report.py on the tiny committed subset of the
reproduction (tests/data/reproduction-tiny: the five studies' --quick runs,
2 x 150 grains): the combined report, the headline numbers and their spreads,
the periodic/open pairs, and the refusal of studies that disagree.

Usage: reproduction_report_test.py DUSTSIM WORK_DIR SOURCE_DIR"""

import json
import os
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True


def main():
    dustsim, work, source = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    root = os.path.join(work, "reproduction")
    shutil.copytree(os.path.join(source, "tests", "data", "reproduction-tiny"), root)
    script = os.path.join(source, "scripts", "reproduction_report.py")
    try:
        import matplotlib  # noqa: F401
        figures = True
    except ImportError:
        figures = False
    cmd = [sys.executable, script, root, "--dustsim", dustsim] + ([] if figures else ["--no-figures"])
    subprocess.run(cmd, check=True)

    s = json.load(open(os.path.join(root, "summary.json")))
    assert [(p["study"], p["finished"], p["jobs"]) for p in s["progress"]] == [
        ("reproduction-central", 4, 4), ("reproduction-peripheral", 4, 4),
        ("reproduction-phase", 4, 4), ("reproduction-transitions", 4, 4), ("transitions-as-run-b0", 0, None),
        ("transitions-as-run-b08", 0, None), ("reproduction-baverage", 0, None), ("reproduction-open", 2, 2)], s["progress"]
    # Phase's b = 0.8 runs at 3 and 40 m/s, seed 1, are peripheral's too: 16 jobs, 14 runs.
    with open(os.path.join(root, "report", "runs.csv")) as f:
        runs = f.read().splitlines()[1:]
    assert len(runs) == 14, len(runs)
    # Central runs at 3 and 40 m/s, two seeds: maximum compaction at 3 m/s, its
    # spread over the two seeds, the results.json values themselves (to the
    # 6 significant digits of the report's runs.csv).
    phi = []
    for seed in (1, 2):
        r = json.load(open(os.path.join(root, "reproduction-central", "jobs", f"b0_n150_v3_s{seed}", "results.json")))
        phi.append(r["filling_factor"])
    c = s["maximum_compaction_b0"]
    assert c["v"] == 3.0, c
    # Both seeds have their maximum below their fastest run (40 m/s): it counts.
    assert c["within_runs"] and [p["within_runs"] for p in c["per_seed"]] == [True, True], c
    assert c["seeds_maximum_v"]["n"] == 2, c
    assert abs(c["filling_factor"]["mean"] - sum(phi) / 2) < 1e-6, (c, phi)
    assert abs(c["filling_factor"]["sd"] - abs(phi[0] - phi[1]) / 2 ** 0.5) < 1e-6, (c, phi)
    # Peripheral: X 0.81-0.82 at 3 m/s, below 0.01 at 40 m/s: the crossing lies between.
    t08 = s["transitions"][1]
    assert t08["b"] == 0.8 and 3.0 < t08["v_of_mean"] < 40.0, t08
    assert t08["seeds"]["n"] == 2, t08
    # The transitions study's points between the grid's velocities join the
    # others' (b = 0 at 18.5 m/s, b = 0.8 at 7 m/s, two seeds each).
    assert t08["x_by_velocity"]["7"]["n"] == 2 and t08["mean_leaves_out"] == [], t08
    assert s["transitions"][0]["x_by_velocity"]["18.5"]["n"] == 2, s["transitions"][0]
    # Beside X, the largest fragment's share N1 / 2N of each run, over seeds.
    n1 = [json.load(open(os.path.join(root, "reproduction-peripheral", "jobs", f"b0.8_n150_v3_s{seed}",
                                      "results.json")))["n1"] / 300 for seed in (1, 2)]
    share = t08["n1_share_by_velocity"]["3"]
    assert share["n"] == 2 and abs(share["mean"] - sum(n1) / 2) < 1e-9, (share, n1)
    # and the largest fragment's filling factor, over seeds (6 digits of runs.csv).
    phi08 = [json.load(open(os.path.join(root, "reproduction-peripheral", "jobs", f"b0.8_n150_v3_s{seed}",
                                         "results.json")))["filling_factor"] for seed in (1, 2)]
    got = t08["filling_by_velocity"]["3"]
    assert got["n"] == 2 and abs(got["mean"] - sum(phi08) / 2) < 1e-6, (got, phi08)
    assert abs(got["sd"] - abs(phi08[0] - phi08[1]) / 2 ** 0.5) < 1e-6, (got, phi08)
    # Periodic and open at 40 m/s, b = 0, both seeds.
    pairs = s["boundaries"]
    assert len(pairs) == 1 and pairs[0]["v"] == 40.0 and pairs[0]["runs"] == 2, pairs
    assert len(s["tau"]) == 12
    # A fit over two bins has no error (tau.csv leaves tau_err empty): the
    # table keeps the row, its error None, and the Markdown says why.
    sys.path.insert(0, os.path.join(source, "scripts"))
    import reproduction_report
    rows = [{"b": "0.8", "v": "85", "tau": "7.1", "tau_err": "", "points": "2"},
            {"b": "0", "v": "85", "tau": "3.5", "tau_err": "0.27", "points": "6"}]
    by_b = {r["b"]: r for r in reproduction_report.tau_table(rows, []) if r["v_table1"] == 85.0}
    assert by_b[0.8]["tau"] == 7.1 and by_b[0.8]["tau_err"] is None and by_b[0.8]["points"] == 2, by_b
    assert by_b[0.0]["tau_err"] == 0.27, by_b
    assert "seeds" not in by_b[0.0], by_b  # a tau.csv without the seed columns: no seed fits
    # Beside the pooled fit, the seeds' own (tau.csv's seed columns, and each
    # seed's value from tau_runs.csv in seed order; other points' runs left out).
    rows = [{"n": "7200", "b": "0", "v": "10", "tau": "2.6", "tau_err": "0.09", "points": "7",
             "seed_fits": "2", "tau_seed_mean": "2.55", "tau_seed_sd": "0.0707"}]
    run_rows = [{"n": "7200", "b": "0", "v": "10", "seed": "2", "tau": "2.6"},
                {"n": "7200", "b": "0", "v": "10", "seed": "1", "tau": "2.5"},
                {"n": "7200", "b": "0.8", "v": "10", "seed": "1", "tau": "9"},
                {"n": "7200", "b": "0", "v": "20", "seed": "1", "tau": "9"}]
    row = next(r for r in reproduction_report.tau_table(rows, run_rows) if r["b"] == 0.0 and r["v_table1"] == 10.0)
    assert row["seeds"] == {"mean": 2.55, "sd": 0.0707, "n": 2}, row
    assert row["per_seed"] == [{"seed": 1, "tau": 2.5}, {"seed": 2, "tau": 2.6}], row
    # The mean X's crossing takes only the velocities that every seed ran: a
    # one-seed point between them (another study's) is left out of the means,
    # not of its seed's own crossing. Closed form: the mean X falls from 0.55
    # (0.5, 0.6) at 2 m/s to 0.05 (0.0, 0.1) at 8 m/s, so it crosses 0.15
    # 0.8 of the way in log v: 2 * 4^0.8 m/s; with the 4 m/s point (one
    # seed, X 0.05) it would cross at 2 * 2^0.8 m/s.
    def run(v, seed, x):
        return {"b": "0.8", "v": str(v), "seed": str(seed), "x": str(x), "n1": "100", "n": "150",
                "filling_factor": "0.3"}
    rows = [run(2, 1, 0.5), run(2, 2, 0.6), run(4, 1, 0.05), run(8, 1, 0.0), run(8, 2, 0.1),
            run(16, 1, 0.0), run(16, 2, 0.0)]
    t = reproduction_report.transition(rows, 0.8)
    assert abs(t["v_of_mean"] - 2.0 * 4.0 ** 0.8) < 1e-9 and t["mean_over_seeds"] == 2 and t["mean_leaves_out"] == [4.0], t
    # Seed 1's own crossing uses its 4 m/s run: (0.5 - 0.15) / (0.5 - 0.05) of the way from 2 to 4 in log v.
    seed1 = next(p["v"] for p in t["per_seed"] if p["seed"] == 1)
    assert abs(seed1 - 2.0 * 2.0 ** (0.35 / 0.45)) < 1e-9, t
    assert t["x_by_velocity"]["4"]["n"] == 1, t  # the table keeps the one-seed point
    md = open(os.path.join(root, "summary.md")).read()
    assert "## Maximum compaction, b = 0" in md and "| reproduction-open | 2 | 2 |" in md
    # The run list: every kept run of the five studies (18, the shared jobs in
    # each of their studies), in (b, v, seed) order, with its results.json values.
    listed = s["runs"]
    assert len(listed) == 18, len(listed)
    central = [r["job"] for r in listed if r["study"] == "reproduction-central"]
    assert central == ["b0_n150_v3_s1", "b0_n150_v3_s2", "b0_n150_v40_s1", "b0_n150_v40_s2"], central
    first = next(r for r in listed if r["job"] == "b0_n150_v3_s1")
    assert abs(first["filling_factor"] - phi[0]) < 1e-12, first
    # Runs of gamma = 0.05 silica, made when that was the default, are "as printed".
    assert first["material"] == "as printed" and s["material_readings"] == ["as printed"], (first, s["material_readings"])
    assert f"| reproduction-central | b0_n150_v3_s1 | as printed | {first['outcome']} |" in md
    # The Figure 1 run (its --quick version): each cluster's largest surviving
    # piece, from results.json's large fragments and their grains' origin.
    fig = s["figures"]
    assert [f["job"] for f in fig] == ["b0.8_n150_v5_s1"], fig
    r = json.load(open(os.path.join(root, "figure1", "jobs", "b0.8_n150_v5_s1", "results.json")))
    for c in (0, 1):
        pure = [f["size"] for f in r["large_fragments"] if f["grains_from"][c] >= 0.9 * f["size"]]
        got = fig[0]["survivors"][c]
        assert got["largest"]["size"] == max(pure), (c, got, pure)
        assert abs(got["fraction"] - max(pure) / 150) < 1e-12, got
    assert "## Figures 1 and 7" in md and "| figure1 | b0.8_n150_v5_s1 |" in md
    if figures:
        assert os.path.getsize(os.path.join(root, "headline.png")) > 10000
        for name in ("fig04_phase_diagram.png", "fig05_filling_vs_v.png"):
            assert os.path.getsize(os.path.join(root, "report", name)) > 1000, name
        # A run with --no-figures renews the tables and keeps the figures
        # already made, byte for byte (it used to drop report/'s figures, and
        # then the Table 1 files that make_figures.py writes beside them).
        def figure_files():
            return {n: open(os.path.join(root, "report", n), "rb").read()
                    for n in os.listdir(os.path.join(root, "report")) if n.endswith(".png") or n.startswith("table1_")}
        made = figure_files()
        assert "table1_tau.md" in made, sorted(made)
        headline = open(os.path.join(root, "headline.png"), "rb").read()
        os.remove(os.path.join(root, "report", "runs.csv"))
        subprocess.run(cmd + ["--no-figures"], check=True, stdout=subprocess.DEVNULL)
        assert os.path.isfile(os.path.join(root, "report", "runs.csv"))
        kept = figure_files()
        assert len(made) >= 3 and kept == made, (sorted(made), sorted(kept))
        assert open(os.path.join(root, "headline.png"), "rb").read() == headline
    as_run(dustsim, work, source, root, figures)
    # Two studies that hold one job id with different configurations are refused.
    bad = os.path.join(root, "reproduction-phase", "jobs", "b0.8_n150_v3_s1", "results.json")
    r = json.load(open(bad))
    r["config"]["collision"]["duration"] *= 2
    json.dump(r, open(bad, "w"))
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 2 and "b0.8_n150_v3_s1" in proc.stderr, (proc.returncode, proc.stderr)
    print("reproduction_report_test: ok")


def as_run(dustsim, work, source, printed_root, figures):
    """The as-run subset (tests/data/reproduction-as-run-tiny: the central and
    b-average studies' --quick runs at gamma = 0.025): its labels, the three
    filling-factor readings, the literal tau, the average over b, and the
    comparison with the printed subset."""
    root = os.path.join(work, "as-run")
    shutil.copytree(os.path.join(source, "tests", "data", "reproduction-as-run-tiny"), root)
    script = os.path.join(source, "scripts", "reproduction_report.py")
    subprocess.run([sys.executable, script, root, "--dustsim", dustsim, "--compare", printed_root]
                   + ([] if figures else ["--no-figures"]), check=True, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(root, "summary.json")))
    assert s["material_readings"] == ["as run"], s["material_readings"]
    assert all(r["material"] == "as run" for r in s["runs"]) and len(s["runs"]) == 26, len(s["runs"])
    # The unit is the measured dimer v_frag of the runs' material, 0.1717 m/s.
    assert abs(s["v_frag"]["unit"] - 0.1717) < 5e-4 and s["v_frag"]["reference"] == 0.17, s["v_frag"]
    # Each reading's maximum: the mean over seeds of results.json's readings at
    # the velocity where that mean is highest (6 digits of runs.csv).
    readings = {c["column"]: c for c in s["compaction_readings_b0"]}
    assert sorted(readings) == ["filling_factor", "filling_factor_all", "filling_factor_significant"], readings
    keys = {"filling_factor": "largest_fragment", "filling_factor_significant": "significant_fragments",
            "filling_factor_all": "all_grains"}
    for column, key in keys.items():
        c = readings[column]
        values = [json.load(open(os.path.join(root, "reproduction-central", "jobs", f"b0_n150_v{c['v']:g}_s{seed}",
                                              "results.json")))["filling_factor_readings"][key] for seed in (1, 2)]
        assert abs(c["filling_factor"]["mean"] - sum(values) / 2) < 1e-6, (column, c, values)
    # The literal reading of tau beside the binned fit, where a fit exists.
    assert all("tau_literal" in r for r in s["tau"] if "tau" in r), s["tau"]
    # The average over b: at 4.93 m/s the b-average study's b = 0, 0.2, 0.4,
    # 0.6 and 0.9 (no 0.8 in this subset: not complete).
    bavg = {r["v"]: r for r in s["b_average"]}
    assert bavg[4.93]["b"] == [0.0, 0.2, 0.4, 0.6, 0.9] and not bavg[4.93]["complete"], bavg
    assert bavg[4.93]["filling_factor"] is not None, bavg
    md = open(os.path.join(root, "summary.md")).read()
    assert "## Averaged over b" in md and "### In each reading" in md
    comparison = open(os.path.join(root, "comparison.md")).read()
    assert "| material | - | as run | as printed |" in comparison, comparison
    assert "near 17 m/s" in comparison and "37.5 % at 4.4 m/s" in comparison, comparison


if __name__ == "__main__":
    main()
