#!/usr/bin/env python3
"""A study turned into an outcome table (docs/tables.md), and its sticking
probability plotted against the speed, one line per impact parameter.

    build/release/dustsim sweep examples/ringl2012/phase-diagram.toml --quick
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/sticking_table.py \
        runs/phase-diagram-quick [--png sticking.png]

dustsim.table() runs the dustsim program built or installed with the package
(dustsim.executable(); $DUSTSIM overrides it).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import dustsim  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", help="a study folder written by `dustsim sweep`")
    ap.add_argument("--png", default="sticking.png", help="the plot")
    args = ap.parse_args()

    table = dustsim.table(args.study)  # also written to STUDY/report/outcome_table.json

    fig, ax = plt.subplots(figsize=(6, 4))
    lines = {}
    for row in table["rows"]:
        key = "averaged over b" if row["averaged_over_b"] else f"b = {row['impact_parameter']:g} R"
        lines.setdefault(key, []).append((row["speed"], row["sticking_probability"], row["runs"]))
    for key, points in lines.items():
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-" if "averaged" not in key else "k--", label=key)
    ax.set_xscale("log")
    ax.set_xlabel("v [m/s]")
    ax.set_ylabel("sticking probability")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=8)
    ax.set_title(f"{table['study']}: {table['runs']} runs")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"table in {args.study}/report/outcome_table.json, plot in {args.png}")


if __name__ == "__main__":
    main()
