#!/usr/bin/env python3
"""scripts/size_study_report.py on synthetic kept runs: the compaction window
against its closed form, the late-census flag, and the page and figures from
a folder laid out as scripts/export_study.py --pictures leaves it.

Usage: size_study_report_test.py SOURCE_DIR WORK_DIR"""

import json
import os
import pathlib
import shutil
import sys

sys.dont_write_bytecode = True


def write_job(folder, n, v, phi, t_end=1e-4, duration=1e-4, late_change=False, settled=False):
    job = folder / "jobs" / f"b0_n{n}_v{v:g}_s1"
    job.mkdir(parents=True)
    results = {
        "config": {"collision": {"grains": n, "speed": v, "impact_parameter": 0.0, "duration": duration},
                   "material": {"surface_energy": 0.025}},
        "outcome": "sticking", "n1": 2 * n - 10, "n2": 3, "x": 0.9, "n_s": 0.001, "fragment_count": 8,
        "time": t_end, "end_reason": "settled" if settled else "t_end", "settled": settled, "settled_time": None,
        "escaped": {"fragments": 0, "grains": 0},
        "filling_factor_readings": {"largest_fragment": phi, "significant_fragments": phi - 0.001, "all_grains": phi - 0.02},
        "steps": int(round(t_end / 5e-11)), "threads": 1, "wall_seconds": 100.0, "wall_seconds_all_attempts": 200.0,
        "code": {"git": "abc1234"},
    }
    (job / "results.json").write_text(json.dumps(results))
    # Settle checks every 2 us; the census changes 4 us before the end, or 20 us before.
    rows = ["step,time,census,fragments,contacts,contact_change,internal_energy,meeting,settled"]
    change_at = t_end - (4e-6 if late_change else 2e-5)
    k = 1
    while k * 2e-6 <= t_end * (1 + 1e-12):
        t = k * 2e-6
        rows.append(f"{k * 40000},{t:g},{'b' if t >= change_at else 'a'},8,100,-1,-1,-1,0")
        k += 1
    (job / "settle.csv").write_text("\n".join(rows) + "\n")
    return job


def main():
    source, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    sys.path.insert(0, str(source / "scripts"))
    import size_study_report as report

    # The window: means 0.30, 0.38, 0.40, 0.35 at v = 1, 2, 4, 8. Maximum 0.40
    # at 4 m/s; the level 0.39 is crossed between 2 and 4 (at 2 + 2 * 0.01 / 0.02
    # = 3) and between 4 and 8 (at 4 + 4 * 0.01 / 0.05 = 4.8).
    c = report.compaction_window({1.0: [0.30], 2.0: [0.37, 0.39], 4.0: [0.40], 8.0: [0.35]})
    assert c["v"] == 4.0 and abs(c["phi"] - 0.40) < 1e-12, c
    assert abs(c["low"] - 3.0) < 1e-9 and abs(c["high"] - 4.8) < 1e-9 and abs(c["width"] - 1.8) < 1e-9, c
    assert not c["at_edge"], c
    # A maximum at the last velocity: no upper edge, flagged.
    c = report.compaction_window({1.0: [0.30], 2.0: [0.35]})
    assert c["v"] == 2.0 and c["at_edge"] and c["high"] is None and c["width"] is None, c
    assert abs(c["low"] - (1.0 + 1.0 * 0.04 / 0.05)) < 1e-9, c

    # The kept layout: two 57,000-grain runs (one with a census change 4 us
    # before its end), one 250,000-grain run with its cut-away, three central runs.
    root = work / "size-study"
    s57 = root / "size-n57000"
    write_job(s57, 57000, 1.0, 0.30, t_end=2e-4, duration=2e-4, late_change=True)
    write_job(s57, 57000, 4.93, 0.36, t_end=6e-5, settled=True)
    s250 = root / "size-n250000"
    big = write_job(s250, 250000, 4.93, 0.34)
    central = work / "central"
    for v, phi in ((1.0, 0.29), (4.0, 0.397), (8.0, 0.347)):
        write_job(central, 7200, v, phi)
    try:
        import matplotlib  # noqa: F401
        import matplotlib.pyplot as plt
        figure, ax = plt.subplots(figsize=(1, 1))
        figure.savefig(big / "final-filling.png")
        figure.savefig(s57 / "jobs" / "b0_n57000_v1_s1" / "final.png")
        figures = True
    except ImportError:
        figures = False
    out = work / "size-study.md"
    if not figures:
        print("size_study_report_test: matplotlib missing, the page and figures are not checked")
        return 0
    report.main(["--root", str(root), "--central", str(central), "--out", str(out)])
    page = out.read_text()
    assert "size-n57000: 2 of 7 runs finished; size-n250000: 1 of 4 runs finished" in page, page
    lines = {line.split("|")[1].strip() + " " + line.split("|")[2].strip(): line for line in page.splitlines()
             if line.startswith("| 57000 |") or line.startswith("| 250000 |")}
    # Census changed 4 us before the cap of 2e-4 s: flagged; 20 us before: not.
    assert "| cap 0.0002 s | yes |" in lines["57000 1"], lines
    assert "| settled | no |" in lines["57000 4.93"], lines
    assert "| cap 0.0001 s | no |" in lines["250000 4.93"], lines
    # grain-steps/s over all attempts: 2 x 250,000 x 2e6 steps / 200 s.
    assert "| 200 | 5e+09 |" in lines["250000 4.93"], lines
    # The 7200 curve's maximum at 4 m/s (0.397), the window between 1 and 4 and between 4 and 8.
    row = [line for line in page.splitlines() if line.startswith("| 7200 | largest fragment |")][0]
    low = 1.0 + 3.0 * (0.29 - 0.387) / (0.29 - 0.397)
    high = 4.0 + 4.0 * (0.397 - 0.387) / (0.397 - 0.347)
    assert f"| 4 | 0.397 | {low:.3g} to {high:.3g} | {high - low:.3g} |" in row, (row, low, high)
    # Cost: the one 250,000-grain run's 5e9 grain-steps/s, 0.2 ns a grain-step, 200 s.
    assert "| 250000 | 1 | 5e+09 | 0.2 | 0.1 |" in page, page
    for name in ("fig08.png", "fig09.png"):
        assert (root / name).stat().st_size > 1000, name
    assert "![Fig. 3](size-study/size-n57000/jobs/b0_n57000_v1_s1/final.png)" in page, page
    assert "![Fig. 9](size-study/fig09.png)" in page, page
    print("size_study_report_test: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
