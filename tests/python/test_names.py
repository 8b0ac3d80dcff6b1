#!/usr/bin/env python3
"""One vocabulary (docs/python.md, "Names"; dustsim/names.py): each quantity
under one name across the config's keys, the outcome table, load_study and
Python's arguments, and the docs.

- every outcome-table column that holds a config key (its definition starts
  with the key) is named by the key's leaf name, or is one of names.OWN_NAMES;
- load_study's set-up columns are their config keys' leaf names (or
  OWN_NAMES), its outcome columns keys of a fresh run's results.json;
- no table column, load_study column or argument of the public functions is
  a config short name (an alias for the command line only) or an old name of
  the mapping;
- docs/config.md, docs/tables.md and docs/python.md write no old name as a
  column or argument except where they give the mapping (a line that says
  "renamed" or "old name", or the "Names" section of docs/python.md).

Usage: test_names.py SOURCE_DIR WORK_DIR"""
import inspect
import pathlib
import re
import shutil
import sys
import warnings

import dustsim
from dustsim import names, runs

source, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


# The config's keys: section.leaf and short name, from docs/config.md (a test
# of the C++ suite keeps it equal to `dustsim keys --format markdown`).
keys, short = {}, set()
section = None
for line in (source / "docs" / "config.md").read_text().splitlines():
    m = re.match(r"## \[(\w+)\]", line)
    if m:
        section = m.group(1)
        continue
    m = re.match(r"\| `(\w+)` \| (`(\w+)`)? ?\|", line)
    if m and section:
        keys[f"{section}.{m.group(1)}"] = m.group(1)
        if m.group(3):
            short.add(m.group(3))
leaves = set(keys.values())
check(len(keys) > 40 and {"speed", "grains", "impact_parameter"} <= leaves and {"v", "n", "b"} <= short,
      f"docs/config.md: {len(keys)} keys, {len(short)} short names")
# A short name that is also a leaf (none today) could not be told apart.
aliases = short - leaves

# A fresh run's results.json: the outcome names.
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
with warnings.catch_warnings():
    warnings.simplefilter("ignore", dustsim.UnsettledWarning)
    result = dustsim.collide({"collision": {"grains": 60, "filling_factor": 0.15, "duration": 1e-7},
                              "output": {"pictures": False, "dumps": False}}, out=work / "run")
results_keys = set(result) - {"run_dir"}

old_columns = set(names.TABLE_COLUMNS_BEFORE_5)
old_arguments = {old for renamed in names.ARGUMENTS.values() for old in renamed}

# The outcome table.
columns = __import__("json").loads(dustsim._dustsim.table_columns("si"))
for c in columns:
    name, definition = c["name"], c["definition"]
    key = re.match(r"((collision|material|model|run)\.\w+)\b", definition)
    if key and not definition.startswith("collision.cluster_kind; a/b"):
        ok = keys.get(key.group(1)) == name or name in names.OWN_NAMES
        check(ok, f"table column {name}: holds {key.group(1)}, named by its leaf or in names.OWN_NAMES")
    check(name not in aliases and name not in old_columns, f"table column {name}: not a short or an old name")
check(any(c["name"] == "speed" for c in columns) and not any(c["name"] == "v" for c in columns),
      "the table's speed column is `speed`")

# load_study's columns.
for name, where in runs._SETUP.items():
    leaf_ok = where[:2] == ("config", "collision") and keys.get(f"collision.{where[2]}") == name
    check(leaf_ok or name in names.OWN_NAMES, f"load_study column {name}: the leaf of {'.'.join(where[1:])}")
for name in runs._OUTCOME:
    check(name in results_keys, f"load_study column {name}: a results.json key")
for name in (*runs._SETUP, *runs._OUTCOME):
    check(name not in aliases and name not in old_columns, f"load_study column {name}: not a short or an old name")

# The public functions' arguments.
for fn in (dustsim.grow, dustsim.collide, dustsim.outcome_at, dustsim.material, dustsim.sweep, dustsim.table,
           dustsim.analyze, dustsim.load_study, dustsim.read_table, dustsim.write_grains):
    for p in inspect.signature(fn).parameters.values():
        if p.kind == p.VAR_KEYWORD or p.name in names.FILE_FIELDS.get(fn.__name__, {}):
            continue
        check(p.name not in aliases and p.name not in old_arguments,
              f"{fn.__name__}({p.name}): not a config short name or an old name")

# The docs: old names only where the mapping is given (the Names section, a
# paragraph or table row that says "renamed" or "old name"); docs/config.md's
# short names are the command line's aliases, some of them the old columns'.
def patterns(doc):
    olds = old_columns - (short if doc == "config.md" else set())
    found = [re.compile(rf"`{re.escape(old)}`") for old in sorted(olds)]
    return found + [re.compile(r"filling_factor_initial"), re.compile(r"grow\(n\b"),
                    re.compile(r"outcome_at\([^)]*\bv\b")]


for doc in ("config.md", "tables.md", "python.md"):
    in_names, number = False, 0
    for paragraph in (source / "docs" / doc).read_text().split("\n\n"):
        first = number + 1
        number += paragraph.count("\n") + 2
        for line in paragraph.splitlines():
            if line.startswith("#"):
                in_names = doc == "python.md" and line.strip() == "## Names"
        if in_names or ("renamed" in paragraph and not paragraph.startswith("|")):
            continue
        for k, line in enumerate(paragraph.splitlines()):
            if "old name" in line:
                continue
            for pattern in patterns(doc):
                if pattern.search(line):
                    check(False, f"docs/{doc}:{first + k} writes an old name ({pattern.pattern}): {line.strip()[:100]}")
check(True, "docs/config.md, docs/tables.md, docs/python.md searched for old names")

# The docs give the mapping as names.py has it.
doc = (source / "docs" / "python.md").read_text()
for old, new in names.TABLE_COLUMNS_BEFORE_5.items():
    check(f"| `{old}` | `{new}` |" in doc, f"docs/python.md, Names: the table column {old} -> {new}")
for function, renamed in names.ARGUMENTS.items():
    for old, new in renamed.items():
        check(f"| `{function}({old}=)` | `{new}=` |" in doc, f"docs/python.md, Names: {function}({old}=) -> {new}=")
for name in names.OWN_NAMES:
    check(f"`{name}`" in doc.split("## Names", 1)[-1], f"docs/python.md, Names: why {name} is its own name")
for function, fields in names.FILE_FIELDS.items():
    for name in fields:
        check(f"`{function}({name}=)`" in doc.split("## Names", 1)[-1], f"docs/python.md, Names: {function}({name}=)")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
