"""Reading what dustsim wrote: a run folder, a study folder, grain files and
outcome tables (docs/python.md). pandas is used where it is installed
(python3-pandas); without it, tables come back as dicts of numpy arrays."""
from __future__ import annotations

import csv
import json
import os
import pathlib
from typing import Any, Union

import numpy as np

from . import _dustsim

try:
    import pandas as _pandas
except ImportError:  # pandas is optional
    _pandas = None


def _read_json(path):
    """A JSON file's contents; a damaged file is an InputError naming it."""
    path = pathlib.Path(path)
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise _dustsim.InputError(f"{path}: not valid JSON ({e.msg} at line {e.lineno}, column {e.colno})") from e
    except UnicodeDecodeError as e:
        raise _dustsim.InputError(f"{path}: not valid JSON (not UTF-8 text: {e.reason} at byte {e.start})") from e


PathLike = Union[str, "os.PathLike[str]"]


def read_grains(path: PathLike) -> dict[str, Any]:
    """A grain file (clusters and states): {"metadata": dict, and per grain
    "position", "velocity", "spin" (n, 3), "radius", "mass", "id", "origin"}
    in SI units, read by the same reader as the command line."""
    metadata, arrays = _dustsim.read_grains(os.fspath(path))
    out = dict(arrays)
    out["metadata"] = json.loads(metadata)
    return out


def _read_csv(path):
    """A CSV file with a header as a dict of numpy arrays (numbers where a
    column is all numbers, else strings); '#' lines are skipped."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    columns = {}
    for k, name in enumerate(header):
        cells = [r[k] if k < len(r) else "" for r in body]
        try:
            columns[name] = np.array([float(c) for c in cells])
        except ValueError:
            columns[name] = np.array(cells)
    return columns


def _table(columns):
    return _pandas.DataFrame(columns) if _pandas is not None else columns


def load_run(run_dir: PathLike) -> dict[str, Any]:
    """A collision's run folder: {"results": results.json as a dict,
    "timeseries": timeseries.csv (DataFrame or dict of arrays), "settle":
    settle.csv if written, "initial", "final": the grain states (read_grains)
    where written, "run_dir"}."""
    run = pathlib.Path(run_dir)
    results_path = run / "results.json"
    if not results_path.exists():
        raise FileNotFoundError(f"{run}: no results.json (not a finished dustsim run folder)")
    out = {"run_dir": str(run), "results": _read_json(results_path)}
    for name in ("timeseries", "settle"):
        if (run / f"{name}.csv").exists():
            out[name] = _table(_read_csv(run / f"{name}.csv"))
    for name in ("initial", "final"):
        if (run / f"{name}.grains").exists():
            out[name] = read_grains(run / f"{name}.grains")
    return out


# The columns load_study takes from every run: the set-up, then the outcome.
_SETUP = {"grains": ("config", "collision", "grains"), "speed": ("config", "collision", "speed"),
          "impact_parameter": ("config", "collision", "impact_parameter"),
          "filling_factor_initial": ("config", "collision", "filling_factor"),
          "cluster_kind": ("config", "collision", "cluster_kind"), "boundary": ("config", "collision", "boundary"),
          "seed": ("config", "collision", "seed"), "material": ("config", "material", "preset")}
_OUTCOME = ("outcome", "n1", "n2", "n_s", "x", "filling_factor", "fragment_count", "contacts", "settled",
            "settled_time", "steps_run", "time", "wall_seconds", "cluster_radius")


def _get(d, path):
    for key in path:
        if not isinstance(d, dict) or key not in d:
            return None
        d = d[key]
    return d


def load_study(study_dir: PathLike) -> Any:
    """Every finished run of a study folder (jobs/*/results.json), one row
    each: "job", the set-up (grains, speed [m/s], impact_parameter [fraction
    of R], filling_factor_initial, cluster_kind, boundary, seed, material)
    and the outcome (outcome, n1, n2, n_s, x, filling_factor, fragment_count,
    contacts, settled, settled_time [s], steps_run, time [s], wall_seconds,
    cluster_radius [m]). A DataFrame with pandas, else a dict of numpy arrays."""
    jobs = sorted(pathlib.Path(study_dir, "jobs").glob("*/results.json"))
    if not jobs:
        raise FileNotFoundError(f"{study_dir}: no jobs/*/results.json (run the study with `dustsim sweep` first)")
    columns = {name: [] for name in ("job", *_SETUP, *_OUTCOME)}
    for path in jobs:
        r = _read_json(path)
        columns["job"].append(path.parent.name)
        for name, where in _SETUP.items():
            columns[name].append(_get(r, where))
        for name in _OUTCOME:
            columns[name].append(r.get(name))
    if _pandas is not None:
        return _pandas.DataFrame(columns)
    return {name: np.array(values) for name, values in columns.items()}


def read_table(path: PathLike) -> Any:
    """An outcome table written by `dustsim table` (docs/tables.md): a JSON
    table as a dict, a CSV table as a DataFrame (or dict of arrays)."""
    path = pathlib.Path(path)
    if path.suffix == ".json":
        return _read_json(path)
    return _table(_read_csv(path))
