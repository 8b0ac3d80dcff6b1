"""Reading what dustsim wrote: a run folder, a study folder, grain files and
outcome tables (docs/python.md). pandas is used where it is installed
(python3-pandas); without it, tables come back as dicts of numpy arrays."""
from __future__ import annotations

import csv
import json
import os
import pathlib
import re
from typing import Any, Optional, Union

import numpy as np

from . import _dustsim
from .names import TABLE_COLUMNS_BEFORE_5, renamed_columns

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


_INTEGER = re.compile(r"[+-]?[0-9]+")


def _typed(cells):
    """A CSV column as numpy: int64 where every cell is an integer, bool where
    every cell is true or false, float64 (NaN for an empty cell) where every
    cell is a number or empty, else strings."""
    present = [c for c in cells if c != ""]
    if present and len(present) == len(cells) and all(_INTEGER.fullmatch(c) for c in cells):
        return np.array([int(c) for c in cells], dtype=np.int64)
    if present and len(present) == len(cells) and all(c in ("true", "false") for c in cells):
        return np.array([c == "true" for c in cells])
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells)


def write_grains(path: PathLike, grains: dict[str, Any], density: Optional[float] = None, kind: str = "cluster",
                 metadata: Optional[dict[str, Any]] = None) -> None:
    """Writes grains as a grain file (docs/collision.md), readable by the
    command line and by collide(clusters=...).

    grains: a dict with "position" (n, 3) [m] and "radius" (n) [m], and
    optionally "velocity", "spin" (n, 3), "id", "origin" (n) (zeros and
    0..n-1 where absent); or what grow() or read_grains() return. density
    [kg/m^3]: the grains' (their masses follow from it); default: the
    material's of a grow() result, a read_grains() result's metadata,
    else from their "mass" if given, else the default material's. kind: "cluster"
    (a cluster to collide) or "state". metadata: more keys for the file's
    metadata line."""
    if density is None:
        density = (grains.get("material") or grains.get("metadata") or {}).get("density")
    if "grains" in grains and isinstance(grains["grains"], dict):  # a grow() result
        grains = grains["grains"]
    for key in ("position", "radius"):
        if key not in grains:
            raise _dustsim.InputError(f"grains: lacks {key!r} (an array per grain); has {sorted(grains)}")
    radius = np.asarray(grains["radius"], dtype=np.float64)
    n = len(radius)
    if density is None:
        if "mass" in grains and n > 0:
            density = float(np.asarray(grains["mass"])[0] / (4.0 / 3.0 * np.pi * radius[0] ** 3))
        else:
            from . import config
            density = config()["material"]["density"]
    meta = {**(metadata or {}), "kind": kind, "density": density}
    zeros = np.zeros((n, 3))
    _dustsim.write_grains(os.fspath(path), json.dumps(meta), np.asarray(grains["position"], dtype=np.float64),
                          np.asarray(grains.get("velocity", zeros), dtype=np.float64),
                          np.asarray(grains.get("spin", zeros), dtype=np.float64), radius,
                          np.asarray(grains.get("id", np.arange(n)), dtype=np.int64),
                          np.asarray(grains.get("origin", np.zeros(n)), dtype=np.int64))


def _read_csv(path):
    """A CSV file with a header, after its leading '#' lines: a DataFrame
    with pandas (its own typing), else a dict of numpy arrays typed by
    _typed."""
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    skip = 0
    while skip < len(lines) and lines[skip].startswith("#"):
        skip += 1
    if _pandas is not None:
        if skip == len(lines):
            return _pandas.DataFrame()
        return _pandas.read_csv(path, skiprows=skip, keep_default_na=False, na_values=[""],
                                true_values=["true"], false_values=["false"])
    rows = list(csv.reader(lines[skip:]))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    return {name: _typed([r[k] if k < len(r) else "" for r in body]) for k, name in enumerate(header)}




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
            out[name] = _read_csv(run / f"{name}.csv")
    for name in ("initial", "final"):
        if (run / f"{name}.grains").exists():
            out[name] = read_grains(run / f"{name}.grains")
    return out


# The columns load_study takes from every run: the set-up, then the outcome.
_SETUP = {"grains": ("config", "collision", "grains"), "speed": ("config", "collision", "speed"),
          "impact_parameter": ("config", "collision", "impact_parameter"),
          "filling_factor_target": ("config", "collision", "filling_factor"),
          "cluster_kind": ("config", "collision", "cluster_kind"), "boundary": ("config", "collision", "boundary"),
          "seed": ("config", "collision", "seed"), "material": ("config", "material", "preset")}
_OUTCOME = ("outcome", "n1", "n2", "n_s", "x", "filling_factor", "fragment_count", "contacts", "settled",
            "settled_time", "steps_run", "time", "wall_seconds", "cluster_radius")
# The unit of each numeric column of load_study (DataFrame.attrs["units"]):
# "1" for a dimensionless number, "R" for a fraction of the clusters' radius.
_UNITS = {"grains": "grains", "speed": "m/s", "impact_parameter": "R", "filling_factor_target": "1",
          "seed": "1", "n1": "grains", "n2": "grains", "n_s": "1", "x": "1", "filling_factor": "1",
          "fragment_count": "fragments", "contacts": "contacts", "settled_time": "s", "steps_run": "steps",
          "time": "s", "wall_seconds": "s", "cluster_radius": "m"}


def _get(d, path):
    for key in path:
        if not isinstance(d, dict) or key not in d:
            return None
        d = d[key]
    return d


def load_study(study_dir: PathLike) -> Any:
    """Every finished run of a study folder (jobs/*/results.json), one row
    each: "job", the set-up (grains, speed [m/s], impact_parameter [fraction
    of R], filling_factor_target (collision.filling_factor), cluster_kind,
    boundary, seed, material)
    and the outcome (outcome, n1, n2, n_s, x, filling_factor, fragment_count,
    contacts, settled, settled_time [s], steps_run, time [s], wall_seconds,
    cluster_radius [m]). A DataFrame with pandas, its attrs["units"] the unit of
    each numeric column ("1": dimensionless; "R": a fraction of the clusters'
    radius), else a dict of numpy arrays."""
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
        frame = _pandas.DataFrame(columns)
        frame.attrs["units"] = dict(_UNITS)
        return frame
    return {name: np.array(values) for name, values in columns.items()}


def read_table(path: PathLike) -> Any:
    """An outcome table written by `dustsim table` (docs/tables.md), under
    schema 5's column names (a table of schema 1 to 4 has its renamed columns
    renamed, dustsim.names): a JSON table as a dict (its "columns" give each
    column's unit), a CSV table as a DataFrame with attrs["units"] (each
    column's unit in the table's units, SI or CGS as its line 2 says; the
    size bins' columns "1") and attrs["schema_version"], or without pandas a
    dict of numpy arrays."""
    path = pathlib.Path(path)
    if path.suffix == ".json":
        table = _read_json(path)
        if table.get("schema_version", 5) < 5:
            table["rows"] = [renamed_columns(r) for r in table.get("rows", [])]
            for c in table.get("columns", []):
                c["name"] = TABLE_COLUMNS_BEFORE_5.get(c["name"], c["name"])
        return table
    with open(path) as f:
        first, second = f.readline(), f.readline()
    version = re.search(r"schema_version=(\d+)", first)
    units = re.search(r" units=(SI|CGS)\b", second)
    table = _read_csv(path)
    renamed = {old: new for old, new in TABLE_COLUMNS_BEFORE_5.items() if old in table}
    if _pandas is None:
        return {renamed.get(k, k): v for k, v in table.items()}
    table = table.rename(columns=renamed)
    unit_of = {c["name"]: c["unit"] for c in json.loads(_dustsim.table_columns("cgs" if units and
                                                                               units.group(1) == "CGS" else "si"))}
    table.attrs["units"] = {name: unit_of.get(name, "1" if name.startswith("mass_fraction_") else None)
                            for name in table.columns}
    table.attrs["schema_version"] = int(version.group(1)) if version else None
    return table
