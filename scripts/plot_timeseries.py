#!/usr/bin/env python3
"""Plot a dustsim time series: energies (top) and contacts and fragments (bottom).

Usage: python3 scripts/plot_timeseries.py TIMESERIES.csv OUT.png [--title T]

The CSV has a header line naming its columns; this script needs
time (s), kinetic_translational, kinetic_rotational, dissipated (J),
contacts and fragments. Other columns (contact_energy, largest_fragment, ...)
are ignored. OUT.png is written atomically: to a temporary file in the same
folder, then renamed.
"""

import argparse
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.ticker import MaxNLocator
except ImportError as missing:
    sys.exit(
        f"plot_timeseries: {missing} in {sys.executable}; "
        "install python3-matplotlib and python3-numpy (scripts/setup.sh) "
        "and run with the system python3"
    )

ENERGIES = [
    ("kinetic_translational", "translational kinetic"),
    ("kinetic_rotational", "rotational kinetic"),
    ("dissipated", "dissipated"),
]
REQUIRED = ["time"] + [name for name, _ in ENERGIES] + ["contacts", "fragments"]


class InputProblem(Exception):
    """The CSV cannot be plotted; the message says why."""


def read_columns(path):
    """Return {column: numpy array} for the REQUIRED columns of the CSV at path."""
    if not os.path.isfile(path):
        raise InputProblem(f"{path}: no such file")
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise InputProblem(f"{path}: empty file, expected a header line")
        header = [h.strip() for h in header]
        missing = [c for c in REQUIRED if c not in header]
        if missing:
            raise InputProblem(
                f"{path}: missing column(s) {', '.join(missing)}; "
                f"found {', '.join(header)}"
            )
        where = {c: header.index(c) for c in REQUIRED}
        rows = []
        for line, row in enumerate(reader, start=2):
            if not row or all(not cell.strip() for cell in row):
                continue
            try:
                rows.append([float(row[where[c]]) for c in REQUIRED])
            except (IndexError, ValueError):
                raise InputProblem(
                    f"{path}, line {line}: expected numbers in {', '.join(REQUIRED)}"
                )
    if not rows:
        raise InputProblem(f"{path}: no data rows after the header")
    data = np.array(rows)
    bad = ~np.isfinite(data)
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise InputProblem(f"{path}: {REQUIRED[col]} is not finite in data row {row + 1}")
    return {c: data[:, k] for k, c in enumerate(REQUIRED)}


def use_log_scale(series):
    """Log axis when the positive values span more than two decades."""
    positive = np.concatenate([s[s > 0] for s in series])
    return positive.size > 0 and positive.max() / positive.min() > 100.0


def count_axis(axis, counts, label, headroom):
    """Integer ticks from zero, with headroom (a factor) above the largest count."""
    axis.set_ylabel(label)
    axis.set_ylim(0, max(1.0, float(counts.max())) * headroom)
    axis.yaxis.set_major_locator(MaxNLocator(integer=True))


def plot(columns, title):
    t_us = columns["time"] * 1e6
    style = "-o" if t_us.size == 1 else "-"  # a single sample is still visible

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))

    for name, label in ENERGIES:
        top.plot(t_us, columns[name], style, label=label, markersize=3)
    if use_log_scale([columns[name] for name, _ in ENERGIES]):
        top.set_yscale("log", nonpositive="mask")
    top.set_ylabel("energy (J)")
    top.legend(loc="best")
    top.grid(True, alpha=0.3)
    if title:
        top.set_title(title)

    contacts = bottom.plot(
        t_us, columns["contacts"], style, color="tab:blue", label="contacts", markersize=3
    )
    # Different headroom on the two axes, so that constant series do not hide each other.
    count_axis(bottom, columns["contacts"], "contacts", 1.1)
    bottom.set_xlabel("time (µs)")
    bottom.grid(True, alpha=0.3)
    right = bottom.twinx()
    fragments = right.plot(
        t_us, columns["fragments"], style, color="tab:orange", label="fragments", markersize=3
    )
    count_axis(right, columns["fragments"], "fragments", 1.3)
    lines = contacts + fragments
    bottom.legend(lines, [line.get_label() for line in lines], loc="best")

    fig.tight_layout()
    return fig


def save_atomically(fig, out):
    """Save to a temporary name next to `out`, then rename it onto `out`."""
    folder, name = os.path.split(os.path.abspath(out))
    tmp = os.path.join(folder, f".{name}.{os.getpid()}.tmp")
    try:
        fig.savefig(tmp, format="png", dpi=150)
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def main(argv=None):
    parser = argparse.ArgumentParser(description="Plot a dustsim time series CSV.")
    parser.add_argument("csv", help="time series CSV with a header line")
    parser.add_argument("out", help="PNG file to write")
    parser.add_argument("--title", default="", help="title above the plots")
    args = parser.parse_args(argv)

    try:
        columns = read_columns(args.csv)
    except InputProblem as e:
        print(f"plot_timeseries: {e}", file=sys.stderr)
        return 2
    fig = plot(columns, args.title)
    try:
        save_atomically(fig, args.out)
    except OSError as e:
        print(f"plot_timeseries: cannot write {args.out}: {e}", file=sys.stderr)
        return 1
    finally:
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
