"""An outcome table (docs/tables.md) as a function of the impact: the value of
a column at a speed v and an impact parameter b between the table's sampled
ones, for a coagulation code that needs outcomes off the study's grid.

    import dustsim
    t = dustsim.read_table("runs/study/report/outcome_table.json")
    p = dustsim.outcome_at(t, "sticking_probability", v=7.0, b=0.3)       # one b
    p = dustsim.outcome_at(t, "sticking_probability", v=7.0)              # the average over b
    f = dustsim.outcome_at(t, "mass_fraction", v=7.0, b=0.3)             # a size-bin array

Linear in log v between the two sampled speeds around v, and linear in b/R
between the two sampled b/R around b (the rows of one b); without b, the
rows averaged over b, in log v alone. The partners are not interpolated:
their grains (n_a, n_b) and the other partner columns (cluster_kind,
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

PARTNER_COLUMNS = ("n_a", "n_b", "cluster_kind", "material", "filling_factor_target", "conditions")


def _rows(table: Any) -> list[dict]:
    """The table's rows as dicts: a JSON table's dict, a CSV's DataFrame or
    dict of arrays (read_table), or a path to either."""
    if isinstance(table, (str, os.PathLike)):
        from .runs import read_table
        table = read_table(table)
    if isinstance(table, dict) and "rows" in table:
        return list(table["rows"])
    if hasattr(table, "to_dict"):  # a pandas DataFrame
        return table.to_dict("records")
    if isinstance(table, dict):  # a dict of arrays
        names = list(table)
        count = len(table[names[0]]) if names else 0
        return [{name: table[name][k] for name in names} for k in range(count)]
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
                         f"(n_a=..., n_b=..., or partners={{column: value}})")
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


def outcome_at(table: Any, column: str, v: float, b: Optional[float] = None, n_a: Optional[int] = None,
               n_b: Optional[int] = None, partners: Optional[dict] = None) -> Any:
    """The value of `column` (a number, or a list for the size-bin arrays of a
    JSON table) at relative speed v [m/s] and impact parameter b [b/R], linear
    in log v and in b between the table's sampled values; b None: the rows
    averaged over b. n_a, n_b and `partners` (other partner columns and their
    values) select the partners where the table holds several."""
    if not isinstance(column, str):
        raise TypeError(f"outcome_at(table, column, v, b=None, n_a=None, n_b=None, partners=None): column must be "
                        f"a column name, not {type(column).__name__}")
    if not isinstance(v, (int, float)) or not v > 0:
        raise ValueError(f"outcome_at: v = {v!r} must be a speed > 0 (m/s)")
    given = dict(partners or {})
    if n_a is not None:
        given["n_a"] = n_a
    if n_b is not None:
        given["n_b"] = n_b
    rows = _partners(_rows(table), given)
    if b is None:
        by_v = {float(r["v"]): r for r in rows if _is_average(r)}
        lo, hi = _bracket(sorted(by_v), float(v), "v")
        at = lambda s: _value(by_v.get(s), column, f"v = {s:g} m/s, averaged over b")  # noqa: E731
        return at(lo) if lo == hi else _mix(at(lo), at(hi), math.log(v / lo) / math.log(hi / lo))
    cells = {(float(r["v"]), float(r["b_over_R"])): r for r in rows if not _is_average(r)}
    v_lo, v_hi = _bracket(sorted({k[0] for k in cells}), float(v), "v")
    b_lo, b_hi = _bracket(sorted({k[1] for k in cells}), float(b), "b")

    def at(s: float, c: float) -> Any:
        return _value(cells.get((s, c)), column, f"v = {s:g} m/s, b = {c:g} R")

    def along_b(s: float) -> Any:
        return at(s, b_lo) if b_lo == b_hi else _mix(at(s, b_lo), at(s, b_hi), (b - b_lo) / (b_hi - b_lo))

    if v_lo == v_hi:
        return along_b(v_lo)
    return _mix(along_b(v_lo), along_b(v_hi), math.log(v / v_lo) / math.log(v_hi / v_lo))
