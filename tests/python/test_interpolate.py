#!/usr/bin/env python3
"""dustsim.outcome_at (python/dustsim/interpolate.py) on a synthetic outcome
table whose columns are known functions of v and b: linear in log v and in b
it must reproduce them exactly, between and at the sampled points, for
numbers and size-bin arrays, for rows of one b and averages over b; it must
refuse what it cannot do (extrapolation, a missing corner or value, partners
it was not given, a bad column or speed). A table of schema 4 (the old column
names) and the old argument names give the same values (dustsim.names)."""
import math
import sys
import warnings

import dustsim

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def raises(what, fn, *args, **kwargs):
    try:
        fn(*args, **kwargs)
    except (ValueError, TypeError) as e:
        check(True, f"{what}: {type(e).__name__}: {e}")
        return str(e)
    check(False, f"{what}: no error")
    return ""


def f(v, b):  # linear in log v and in b: interpolation reproduces it exactly
    return 0.1 + 0.2 * math.log(v) - 0.3 * b + 0.05 * math.log(v) * b


def row(n, v, b, kind="random"):
    return {"grains": n, "grains_b": n, "cluster_kind": kind, "material": "silica", "filling_factor_target": 0.205,
            "conditions": "", "speed": v, "averaged_over_b": b is None, "impact_parameter": b,
            "value": f(v, 0.4 if b is None else b), "mass_fraction": [f(v, 0.0 if b is None else b), 1.0],
            "tau": None if (v, b) == (10.0, 0.8) else 2.5}


vs, bs = [1.0, 3.0, 10.0], [0.0, 0.4, 0.8]
rows = [row(1000, v, b) for v in vs for b in bs] + [row(1000, v, None) for v in vs]
table = {"schema": "dustsim-outcome-table", "schema_version": 5, "rows": rows}

for v, b in [(1.0, 0.0), (3.0, 0.4), (2.0, 0.2), (5.5, 0.7), (10.0, 0.8), (1.7, 0.8)]:
    got = dustsim.outcome_at(table, "value", speed=v, impact_parameter=b)
    check(abs(got - f(v, b)) < 1e-12, f"value at v={v}, b={b}: {got:.12g} (exact {f(v, b):.12g})")
got = dustsim.outcome_at(table, "value", speed=4.0)
check(abs(got - f(4.0, 0.4)) < 1e-12, f"the average over b in log v: {got:.12g}")
arr = dustsim.outcome_at(table, "mass_fraction", speed=2.0, impact_parameter=0.6)
check(len(arr) == 2 and abs(arr[0] - f(2.0, 0.6)) < 1e-12 and arr[1] == 1.0, f"a size-bin array: {arr}")

e = raises("v above the sampled range", dustsim.outcome_at, table, "value", speed=20.0, impact_parameter=0.0)
check("does not extrapolate" in e and "[1, 10]" in e, "the error names the sampled range")
raises("b beyond the sampled range", dustsim.outcome_at, table, "value", speed=2.0, impact_parameter=0.9)
raises("an empty value at a corner", dustsim.outcome_at, table, "tau", speed=5.0, impact_parameter=0.7)
check(dustsim.outcome_at(table, "tau", speed=2.0, impact_parameter=0.3) == 2.5, "a value where every corner has one")
raises("a column the table lacks", dustsim.outcome_at, table, "no_such_column", speed=2.0, impact_parameter=0.0)
raises("a speed that is not one", dustsim.outcome_at, table, "value", speed=-1.0)
raises("a column that is not a name", dustsim.outcome_at, table, 3, speed=2.0)
raises("a table that is none", dustsim.outcome_at, 42, "value", speed=2.0)

# A missing corner: drop (3, 0.4); between 1 and 3 m/s at b in (0, 0.8) it is needed.
holed = {"rows": [r for r in rows if not (r["speed"] == 3.0 and r["impact_parameter"] == 0.4)]}
e = raises("a missing corner", dustsim.outcome_at, holed, "value", speed=2.0, impact_parameter=0.2)
check("speed = 3 m/s, impact_parameter = 0.4 R" in e, "the error names the missing corner")

# Two sizes: partners are selected, never interpolated.
two = {"rows": rows + [row(8000, v, b) for v in vs for b in bs]}
e = raises("several partners, none named", dustsim.outcome_at, two, "value", speed=2.0, impact_parameter=0.0)
check("grains=1000" in e and "grains=8000" in e, "the error lists the partners")
check(abs(dustsim.outcome_at(two, "value", speed=2.0, impact_parameter=0.0, grains=8000, grains_b=8000)
          - f(2.0, 0.0)) < 1e-12,
      "grains, grains_b select the partners")
raises("a size not in the table", dustsim.outcome_at, two, "value", speed=2.0, impact_parameter=0.0, grains=4000,
       grains_b=4000)
kinds = {"rows": rows + [row(1000, v, b, "bpca") for v in vs for b in bs]}
check(abs(dustsim.outcome_at(kinds, "value", speed=2.0, impact_parameter=0.0, partners={"cluster_kind": "bpca"})
          - f(2.0, 0.0)) < 1e-12, "partners= selects by another partner column")

# Schema 4's column names (n_a, n_b, v, b_over_R) and the old argument names.
old = {"schema": "dustsim-outcome-table", "schema_version": 4,
       "rows": [{{"grains": "n_a", "grains_b": "n_b", "speed": "v", "impact_parameter": "b_over_R"}.get(k, k): x
                 for k, x in r.items()} for r in two["rows"]]}
check("n_a" in old["rows"][0] and "v" in old["rows"][0], "the schema-4 table has the old names")
check(dustsim.outcome_at(old, "value", speed=5.5, impact_parameter=0.7, grains=8000)
      == dustsim.outcome_at(two, "value", speed=5.5, impact_parameter=0.7, grains=8000),
      "a schema-4 table gives the same values under schema 5's names")
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    got = dustsim.outcome_at(old, "value", v=5.5, b=0.7, n_a=1000)
check(got == dustsim.outcome_at(table, "value", speed=5.5, impact_parameter=0.7)
      and sorted(str(w.message).split(":")[1].split("=")[0].strip() for w in caught
                 if issubclass(w.category, DeprecationWarning)) == ["b", "n_a", "v"],
      f"the old argument names work, each with a DeprecationWarning ({[str(w.message) for w in caught]})")
raises("an argument under both names", dustsim.outcome_at, table, "value", speed=2.0, v=2.0)
raises("an unknown argument", dustsim.outcome_at, table, "value", speed=2.0, velocity=2.0)

sys.exit(1 if failures else 0)
