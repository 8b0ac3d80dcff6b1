#!/usr/bin/env bash
# End-to-end test of `dustsim table` (docs/tables.md) on the quick phase
# diagram (examples/ringl2012/phase-diagram.toml --quick: 4 v x 3 b x 2 seeds
# of 2 x 150 grains):
#  1. the table in CSV and JSON (4 v x (3 b + their average) = 16 rows), each row checked against the results.json
#     files it came from, and tau against the report's tau.csv
#     (check_outcome_table.py);
#  2. the default path STUDY_DIR/report/outcome_table.csv;
#  3. errors: a folder without a study, a study without finished jobs and an
#     unknown --format exit 2 with a message naming the problem, and write nothing.
# Usage: table_test.sh DUSTSIM WORK_DIR SOURCE_DIR PYTHON
set -euo pipefail
dustsim=$1
work=$2
src=$3
python=$4
rm -rf "$work"
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

study="$work/phase-diagram-quick"
"$dustsim" sweep "$src/examples/ringl2012/phase-diagram.toml" --quick --out "$study" --parallel 2 > "$work/sweep.log"
"$dustsim" report "$study" --no-figures > "$work/report.log"

# 1. CSV and JSON, checked against the runs.
"$dustsim" table "$study" --out "$work/table.csv" > "$work/table-csv.log"
"$dustsim" table "$study" --format json --out "$work/table.json" > "$work/table-json.log"
grep -q "outcome table of 24 finished jobs (of 24): 16 rows" "$work/table-csv.log" \
  || fail "unexpected summary: $(cat "$work/table-csv.log")"
[ "$(head -n 1 "$work/table.csv")" = "# dustsim-outcome-table schema_version=5 (docs/tables.md)" ] \
  || fail "CSV schema line: $(head -n 1 "$work/table.csv")"
"$python" "$src/tests/sweep/check_outcome_table.py" "$study" "$work/table.csv" "$work/table.json" \
  "$study/report/tau.csv"

# E_break is the dimer's of the runs' material and law (dustsim vfrag on a job's config).
job=$(ls "$study/jobs" | head -n 1)
"$dustsim" vfrag --config "$study/jobs/$job/config.toml" --json > "$work/vfrag.json"
"$python" - "$work/vfrag.json" "$work/table.json" <<'EOF'
import json, math, sys
e_break = json.load(open(sys.argv[1]))["e_break"]
rows = json.load(open(sys.argv[2]))["rows"]
bad = [r["break_energy"] for r in rows if not math.isclose(r["break_energy"], e_break, rel_tol=1e-12)]
if bad:
    sys.exit(f"FAIL: break_energy {bad[:3]} against dustsim vfrag's {e_break}")
EOF

# CGS: the dimensional columns scaled (m -> cm, kg -> g, J -> erg, m/s -> cm/s), the rest as in SI.
"$dustsim" table "$study" --format json --units cgs --out "$work/table-cgs.json" > /dev/null
"$python" - "$work/table.json" "$work/table-cgs.json" <<'EOF'
import json, math, sys
si, cgs = (json.load(open(p)) for p in sys.argv[1:3])
factor = {"m": 1e2, "kg": 1e3, "J": 1e7, "m/s": 1e2}
label = {"m": "cm", "kg": "g", "J": "erg", "m/s": "cm/s"}
assert si["units"] == "SI" and cgs["units"] == "CGS", (si["units"], cgs["units"])
for c_si, c_cgs in zip(si["columns"], cgs["columns"]):
    assert c_cgs["unit"] == label.get(c_si["unit"], c_si["unit"]), (c_si, c_cgs)
    f = factor.get(c_si["unit"], 1.0)
    for a, b in zip(si["rows"], cgs["rows"]):
        x, y = a[c_si["name"]], b[c_si["name"]]
        if isinstance(x, (int, float)) and not isinstance(x, bool):
            assert math.isclose(y, f * x, rel_tol=1e-12, abs_tol=0.0), (c_si["name"], x, y)
        else:
            assert x == y, (c_si["name"], x, y)
EOF

# 2. The default path.
"$dustsim" table "$study" > /dev/null
cmp -s "$study/report/outcome_table.csv" "$work/table.csv" || fail "the default table differs from --out's"

# 3. Errors: exit 2, the problem named, nothing written.
# expect_error MESSAGE OUT ARGS...
expect_error() {
  local message=$1 out=$2 status=0 output
  shift 2
  output=$("$dustsim" table "$@" --out "$out" 2>&1) || status=$?
  [ "$status" -eq 2 ] || fail "dustsim table $*: exit $status, expected 2: $output"
  [[ "$output" == *"$message"* ]] || fail "dustsim table $*: message lacks '$message': $output"
  [ ! -e "$out" ] || fail "dustsim table $*: wrote $out"
}
mkdir -p "$work/not-a-study" "$work/no-jobs"
cp "$study/manifest.json" "$work/no-jobs/"
expect_error "has no manifest.json" "$work/e1.csv" "$work/not-a-study"
expect_error "has no finished jobs" "$work/e2.csv" "$work/no-jobs"
expect_error '--format = xml: must be "csv" or "json"' "$work/e3.csv" "$study" --format xml
expect_error '--units = furlong: must be "si" or "cgs"' "$work/e5.csv" "$study" --units furlong
expect_error "its folder does not exist" "$work/no-such-folder/t.csv" "$study"
[ ! -e "$work/no-jobs/report" ] || fail "a failed table made a report folder"
echo "table tests passed"
