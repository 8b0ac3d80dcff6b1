"""An outcome table (docs/tables.md) as a function of the impact: the value of
a column at a speed and an impact parameter between the table's sampled
ones, for a coagulation code that needs outcomes off the study's grid.

    import dustsim
    t = dustsim.read_table("runs/study/report/outcome_table.json")
    p = dustsim.outcome_at(t, "sticking_probability", speed=7.0, impact_parameter=0.3)  # one b
    p = dustsim.outcome_at(t, "sticking_probability", speed=7.0)    # the average over b
    f = dustsim.outcome_at(t, "mass_fraction", speed=7.0, impact_parameter=0.3)  # a size-bin array

Linear in log v between the two sampled speeds around the speed, and linear
in b/R between the two sampled b/R around the impact parameter (the rows of
one b); without it, the rows averaged over b, in log v alone. The partners
are not interpolated: their grains (grains, grains_b) and the other partner
columns (cluster_kind,
material, filling_factor_target, conditions) must be those of rows of the
table, since outcomes change with size and structure in ways a line between
two sampled sizes need not follow (docs/size-study.md). Outside the sampled
range, or where a corner of the interpolation has no row or no value, it
raises ValueError naming what is missing: it never extrapolates.
"""
from __future__ import annotations

import bisect
import math
import os
from typing import Any, Optional, Sequence

from .names import new_arguments, renamed_columns

PARTNER_COLUMNS = ("grains", "grains_b", "cluster_kind", "material", "filling_factor_target", "conditions")


def _rows(table: Any) -> list[dict]:
    """The table's rows as dicts: a JSON table's dict, a CSV's DataFrame or
    dict of arrays (read_table), or a path to either."""
    if isinstance(table, (str, os.PathLike)):
        from .runs import read_table
        table = read_table(table)
    if isinstance(table, dict) and "rows" in table:
        return [renamed_columns(r) for r in table["rows"]]
    if hasattr(table, "to_dict"):  # a pandas DataFrame
        return [renamed_columns(r) for r in table.to_dict("records")]
    if isinstance(table, dict):  # a dict of arrays
        names = list(table)
        count = len(table[names[0]]) if names else 0
        return [renamed_columns({name: table[name][k] for name in names}) for k in range(count)]
    raise TypeError("outcome_at(table, ...): table must be an outcome table (read_table's result) or its path, "
                    f"not {type(table).__name__}")


def _missing(x: Any) -> bool:
    return x is None or x == "" or (isinstance(x, float) and math.isnan(x))


def _is_average(row: dict) -> bool:
    a = row.get("averaged_over_b")
    return a is True or a == "true" or (not isinstance(a, str) and bool(a))


def _partners(rows: list[dict], given: dict) -> list[dict]:
    """The rows of the one group of partners that `given` (column -> value) selects."""
    for name, value in given.items():
        rows = [r for r in rows if r.get(name) == value or (isinstance(value, (int, float)) and not
                                                              _missing(r.get(name)) and float(r[name]) == value)]
    groups = {tuple(str(r.get(c)) for c in PARTNER_COLUMNS) for r in rows}
    if not rows:
        raise ValueError(f"outcome_at: no row of the table has {given}: partners are not interpolated")
    if len(groups) > 1:
        listed = "; ".join(", ".join(f"{c}={g[k]}" for k, c in enumerate(PARTNER_COLUMNS)) for g in sorted(groups))
        raise ValueError(f"outcome_at: the table holds several partners ({listed}): name them "
                         f"(grains=..., grains_b=..., or partners={{column: value}})")
    return rows


def _bracket(values: Sequence[float], x: float, what: str) -> tuple[float, float]:
    """The two sampled values around x (equal when x is one of them)."""
    if not values:
        raise ValueError(f"outcome_at: the table has no {what} for these partners")
    if not (values[0] <= x <= values[-1]):
        raise ValueError(f"outcome_at: {what} = {x:g} is outside the sampled range [{values[0]:g}, "
                         f"{values[-1]:g}]: outcome_at does not extrapolate")
    k = bisect.bisect_left(values, x)
    if values[k] == x:
        return x, x
    return values[k - 1], values[k]


def _value(row: Optional[dict], column: str, where: str) -> Any:
    if row is None:
        raise ValueError(f"outcome_at: the table has no row at {where}")
    if column not in row:
        raise ValueError(f"outcome_at: the table has no column {column!r}")
    x = row[column]
    if isinstance(x, list):
        return [float(y) for y in x]
    if _missing(x):
        raise ValueError(f"outcome_at: column {column!r} is empty at {where}")
    return float(x)


def _mix(a: Any, b: Any, t: float) -> Any:
    """(1 - t) a + t b, for numbers or equal-length lists."""
    if isinstance(a, list):
        return [(1.0 - t) * x + t * y for x, y in zip(a, b)]
    return (1.0 - t) * a + t * b


def outcome_at(table: Any, column: str, speed: Optional[float] = None, impact_parameter: Optional[float] = None,
               grains: Optional[int] = None, grains_b: Optional[int] = None, partners: Optional[dict] = None,
               **old_names: Any) -> Any:
    """The value of `column` (a number, or a list for the size-bin arrays of a
    JSON table) at relative speed `speed` [m/s] and `impact_parameter` [b/R],
    linear in log v and in b between the table's sampled values;
    impact_parameter None: the rows averaged over b. grains, grains_b and
    `partners` (other partner columns and their values) select the partners
    where the table holds several. A table of schema 1 to 4 is read under
    schema 5's column names (dustsim.names); the old argument names v, b, n_a,
    n_b still work, with a DeprecationWarning."""
    given = new_arguments("outcome_at", old_names, {"speed": speed, "impact_parameter": impact_parameter,
                                                    "grains": grains, "grains_b": grains_b})
    speed, b = given["speed"], given["impact_parameter"]
    if not isinstance(column, str):
        raise TypeError(f"outcome_at(table, column, speed, impact_parameter=None, grains=None, grains_b=None, "
                        f"partners=None): column must be a column name, not {type(column).__name__}")
    if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not speed > 0:
        raise ValueError(f"outcome_at: speed = {speed!r} must be a speed > 0 (m/s)")
    chosen = renamed_columns(dict(partners or {}))
    for name in ("grains", "grains_b"):
        if given[name] is not None:
            chosen[name] = given[name]
    rows = _partners(_rows(table), chosen)
    if b is None:
        by_v = {float(r["speed"]): r for r in rows if _is_average(r)}
        lo, hi = _bracket(sorted(by_v), float(speed), "speed")
        at = lambda s: _value(by_v.get(s), column, f"speed = {s:g} m/s, averaged over b")  # noqa: E731
        return at(lo) if lo == hi else _mix(at(lo), at(hi), math.log(speed / lo) / math.log(hi / lo))
    cells = {(float(r["speed"]), float(r["impact_parameter"])): r for r in rows if not _is_average(r)}
    v_lo, v_hi = _bracket(sorted({k[0] for k in cells}), float(speed), "speed")
    b_lo, b_hi = _bracket(sorted({k[1] for k in cells}), float(b), "impact_parameter")

    def at(s: float, c: float) -> Any:
        return _value(cells.get((s, c)), column, f"speed = {s:g} m/s, impact_parameter = {c:g} R")

    def along_b(s: float) -> Any:
        return at(s, b_lo) if b_lo == b_hi else _mix(at(s, b_lo), at(s, b_hi), (b - b_lo) / (b_hi - b_lo))

    if v_lo == v_hi:
        return along_b(v_lo)
    return _mix(along_b(v_lo), along_b(v_hi), math.log(speed / v_lo) / math.log(v_hi / v_lo))
