"""One vocabulary (docs/python.md, "Names"): an input is named by its config
key's leaf name (collision.speed -> speed), an outcome by its results.json
key (n1, x, filling_factor, ...), in load_study's columns, the outcome
table's columns and Python's arguments alike. The config's short names (v,
b, n, phi, t_end, ...) are aliases on the command line and in `set` only.

This module is the one mapping from the names that kept files and earlier
code used to the current ones, and the list of the names that are neither a config
leaf nor a results.json key (with the reason); the readers and the argument
handling use it, and tests/python/test_names.py checks the docs and the
columns against it.
"""
from __future__ import annotations

import warnings
from typing import Any

# Outcome-table columns of schema versions 1 to 4 (docs/tables.md), under
# the names of version 5: read_table and outcome_at rename them.
TABLE_COLUMNS_BEFORE_5 = {
    "n_a": "grains",
    "n_b": "grains_b",
    "v": "speed",
    "b_over_R": "impact_parameter",
    "b_values": "impact_parameter_values",
}

# Python arguments renamed to config leaf names; the old ones still work,
# with a DeprecationWarning.
ARGUMENTS = {
    "grow": {"n": "grains", "phi": "filling_factor", "kind": "cluster_kind", "radius": "cluster_radius"},
    "outcome_at": {"v": "speed", "b": "impact_parameter", "n_a": "grains", "n_b": "grains_b"},
}

# Names of table and load_study columns that are neither a config leaf
# name nor a results.json key, and why.
OWN_NAMES = {
    "filling_factor_target": "collision.filling_factor, the filling factor the clusters are grown to: "
                             "results.json's filling_factor is the outcome's (the largest fragment's)",
    "impact_parameter_values": "the collision.impact_parameter values a row averaged over b holds",
    "material": "material.preset",
    "job": "the job's folder name in the study",
}

# Arguments that name a field of a file dustsim writes, not a config key.
FILE_FIELDS = {
    "write_grains": {"kind": "the grain file header's kind, \"cluster\" or \"state\" (docs/collision.md, "
                             "\"Grain files\"), not collision.cluster_kind"},
}


def renamed_columns(row: dict) -> dict:
    """A table row (column -> value) with the columns of schema 1 to 4 under
    their version-5 names."""
    return {TABLE_COLUMNS_BEFORE_5.get(k, k): v for k, v in row.items()}


def new_arguments(function: str, given: dict[str, Any], values: dict[str, Any]) -> dict[str, Any]:
    """`values` (argument -> value) with the old-named arguments of `function`
    in `given` moved to their new names (a DeprecationWarning each); a
    TypeError for an unknown argument or one given under both names."""
    names = ARGUMENTS[function]
    out = dict(values)
    for old, value in given.items():
        if old not in names:
            raise TypeError(f"{function}() got an unexpected keyword argument {old!r}")
        new = names[old]
        if out.get(new) is not None:
            raise TypeError(f"{function}(): {old}= is the old name of {new}=; give one of them")
        warnings.warn(f"{function}(): {old}= is now {new}= (docs/python.md, \"Names\")", DeprecationWarning,
                      stacklevel=3)
        out[new] = value
    return out
