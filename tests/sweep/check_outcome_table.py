#!/usr/bin/env python3
"""Checks `dustsim table` output against the results.json files it came from.

Usage: check_outcome_table.py STUDY_DIR TABLE.csv TABLE.json [REPORT_TAU.csv]

Recomputes every row of docs/tables.md from STUDY_DIR/jobs/*/results.json,
independently of dustsim's code: for each (partners, v, b) the run count,
sticking probability, largest and second-largest fragment mass fractions
(mean, sample standard deviation), the largest fragment over the larger
partner and the growth efficiency, the mass fraction per log2 size bin (with
and without the two largest fragments), the remnant and transfer statistics,
the second-largest fragment's filling factor and radius, the impact energy
and its ratio to N E_roll; for the averages over b the area weights of
docs/sweeps.md and the mixture standard deviation. Checks the CSV's schema
line and header, the JSON's schema_version, that both hold the same rows,
and (given the report's tau.csv) that tau equals the report's.
Python 3 standard library only. Exit status 0 if all checks pass.
"""
import csv
import json
import math
import os
import statistics
import sys

SCHEMA_VERSION = 5
SCHEMA_LINE = f"# dustsim-outcome-table schema_version={SCHEMA_VERSION} (docs/tables.md)"
LARGE_FRAGMENT = 10  # fragments above this size are listed in large_fragments


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def close(a, b, what, rel=1e-6, abs_tol=1e-12):
    if a is None or b is None:
        if a is not b:
            fail(f"{what}: {a} != {b}")
        return
    if not math.isclose(float(a), float(b), rel_tol=rel, abs_tol=abs_tol):
        fail(f"{what}: table {a}, expected {b}")


def mean(x):
    return sum(x) / len(x)


def wilson(p, n, z=1.959963984540054):
    """The 95 % Wilson score interval of a proportion p over n trials."""
    z2n = z * z / n
    centre = (p + z2n / 2) / (1 + z2n)
    half = z / (1 + z2n) * math.sqrt(p * (1 - p) / n + z2n / (4 * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def sd(x):
    return statistics.stdev(x) if len(x) > 1 else 0.0


def runs_of(study_dir):
    """Each finished job's results.json, with the manifest's varied values."""
    with open(os.path.join(study_dir, "manifest.json")) as f:
        manifest = json.load(f)
    runs = []
    for job in manifest["jobs"]:
        path = os.path.join(study_dir, "jobs", job["id"], "results.json")
        if not os.path.exists(path):
            continue
        if set(job["point"]) - {"v", "b", "n", "seed"}:
            fail("this check knows studies varying v, b, n and seed only")
        with open(path) as f:
            runs.append(json.load(f))
    return runs


def bins_for(max_grains):
    bins, lo = [], 1
    while lo <= max_grains:
        bins.append((lo, 2 * lo - 1))
        lo *= 2
    return bins


def bin_of(size, bins):
    return min(int(math.floor(math.log2(size))), len(bins) - 1)


def per_run(r, bins):
    """What one run contributes: docs/tables.md's per-run quantities."""
    c = r["config"]
    material = c["material"]
    m0 = 4.0 / 3.0 * math.pi * material["grain_radius"] ** 3 * material["density"]
    n_a, n_b = r["clusters"][0]["n"], r["clusters"][1]["n"]
    grains = r["grains"]
    fractions = [0.0] * len(bins)
    for s in r["fragment_sizes"]:
        fractions[bin_of(s, bins)] += s / grains
    rest = [0.0] * len(bins)
    for s in sorted(r["fragment_sizes"], reverse=True)[2:]:
        rest[bin_of(s, bins)] += s / grains
    # E_imp = (1/2) mu v^2, mu = m0 n_a n_b / (n_a + n_b); E_roll = 6 pi^2 gamma (R/2) xi.
    v = c["collision"]["speed"]
    e_imp = 0.5 * m0 * n_a * n_b / (n_a + n_b) * v * v
    e_roll = 6.0 * math.pi ** 2 * material["surface_energy"] * material["grain_radius"] / 2.0 \
        * material["rolling_yield_distance"]
    kind_a, kind_b = c["collision"]["cluster_kind"], c["collision"].get("cluster_kind_b", "")
    kind = kind_a if kind_b in ("", kind_a) else f"{kind_a}/{kind_b}"
    larger, smaller = max(n_a, n_b), min(n_a, n_b)
    out = {
        "key": (n_a, n_b, kind, c["material"]["preset"],
                c["collision"]["filling_factor"], c["collision"]["speed"]),
        "b": c["collision"]["impact_parameter"],
        "m0": m0, "grains": grains,
        "sticking": 1.0 if r["outcome"] == "sticking" else 0.0,
        "settled": 1.0 if r["settled"] else 0.0,
        "m1": r["n1"] / grains, "m2": r["n2"] / grains,
        "over_larger": r["n1"] / larger, "efficiency": (r["n1"] - larger) / smaller,
        "fractions": fractions, "rest": rest, "remnant": None, "second": None,
        "impact_offset": r["impact_offset"],
        "e_imp": e_imp, "e_imp_roll": e_imp / ((n_a + n_b) * e_roll), "n": n_a + n_b,
    }
    if r["n2"] > LARGE_FRAGMENT and len(r["large_fragments"]) > 1:
        f = r["large_fragments"][1]
        if f["size"] != r["n2"]:
            fail("large_fragments[1] is not the second-largest fragment")
        out["second"] = {"phi": f["filling_factor"], "radius": f["radius"]}
    if r["n1"] > LARGE_FRAGMENT and r["large_fragments"]:
        f = r["large_fragments"][0]
        if f["size"] != r["n1"]:
            fail("large_fragments[0] is not the largest fragment")
        g = f["grains_from"]
        if n_a != n_b:
            small = 0 if n_a < n_b else 1
        else:
            small = 0 if g[0] < g[1] else 1
        out["remnant"] = {"phi": f["filling_factor"], "radius": f["radius"],
                          "rg": f["radius_of_gyration"], "transfer": g[small] * m0,
                          "fraction": g[small] / (n_a if small == 0 else n_b)}
    return out


def expected_b_row(runs):
    rem = [r["remnant"] for r in runs if r["remnant"]]
    row = {
        "runs": len(runs),
        "sticking_probability": mean([r["sticking"] for r in runs]),
        "settled_fraction": mean([r["settled"] for r in runs]),
        "all_settled": all(r["settled"] == 1.0 for r in runs),
        "sticking_probability_low": wilson(mean([r["sticking"] for r in runs]), len(runs))[0],
        "sticking_probability_high": wilson(mean([r["sticking"] for r in runs]), len(runs))[1],
        "m1_fraction_mean": mean([r["m1"] for r in runs]), "m1_fraction_std": sd([r["m1"] for r in runs]),
        "m2_fraction_mean": mean([r["m2"] for r in runs]), "m2_fraction_std": sd([r["m2"] for r in runs]),
        "largest_over_larger_mean": mean([r["over_larger"] for r in runs]),
        "largest_over_larger_std": sd([r["over_larger"] for r in runs]),
        "growth_efficiency_mean": mean([r["efficiency"] for r in runs]),
        "growth_efficiency_std": sd([r["efficiency"] for r in runs]),
        "total_mass": mean([r["grains"] * r["m0"] for r in runs]),
        "impact_offset": mean([r["impact_offset"] for r in runs]),
        "mass_fraction": [mean([r["fractions"][k] for r in runs]) for k in range(len(runs[0]["fractions"]))],
        "mass_fraction_rest": [mean([r["rest"][k] for r in runs]) for k in range(len(runs[0]["rest"]))],
        "remnant_runs": len(rem),
        "second_runs": len([r for r in runs if r["second"]]),
        "impact_energy_mean": mean([r["e_imp"] for r in runs]), "impact_energy_std": sd([r["e_imp"] for r in runs]),
        "impact_energy_per_rolling_mean": mean([r["e_imp_roll"] for r in runs]),
        "impact_energy_per_rolling_std": sd([r["e_imp_roll"] for r in runs]),
    }
    second = [r["second"] for r in runs if r["second"]]
    for name, field in [("second_filling_factor", "phi"), ("second_radius", "radius")]:
        values = [x[field] for x in second]
        row[name + "_mean"] = mean(values) if values else None
        row[name + "_std"] = sd(values) if values else None
    for name, field in [("remnant_filling_factor", "phi"), ("remnant_radius", "radius"),
                        ("remnant_radius_of_gyration", "rg"), ("transfer_mass", "transfer"),
                        ("transfer_fraction", "fraction")]:
        values = [x[field] for x in rem]
        row[name + "_mean"] = mean(values) if values else None
        row[name + "_std"] = sd(values) if values else None
    return row


def area_weights(x):
    """docs/sweeps.md: trapezoid rule on 2x over the sampled b/R, sum 1."""
    if len(x) == 1:
        return [1.0]
    w = []
    for i, xi in enumerate(x):
        left = xi - x[i - 1] if i > 0 else 0.0
        right = x[i + 1] - xi if i + 1 < len(x) else 0.0
        w.append(2.0 * xi * 0.5 * (left + right))
    return [v / sum(w) for v in w]


def mixture(means, sds, w):
    m = sum(wi * mi for wi, mi in zip(w, means))
    var = sum(wi * (si * si + (mi - m) ** 2) for wi, mi, si in zip(w, means, sds))
    return m, math.sqrt(var)


def expected_average(rows_by_b):
    bs = sorted(rows_by_b)
    w = area_weights(bs)
    rows = [rows_by_b[b] for b in bs]
    avg = {"runs": sum(r["runs"] for r in rows),
           "sticking_probability": sum(wi * r["sticking_probability"] for wi, r in zip(w, rows)),
           "settled_fraction": sum(wi * r["settled_fraction"] for wi, r in zip(w, rows)),
           "sticking_probability_low": wilson(sum(wi * r["sticking_probability"] for wi, r in zip(w, rows)),
                                              1 / sum(wi * wi / r["runs"] for wi, r in zip(w, rows)))[0],
           "sticking_probability_high": wilson(sum(wi * r["sticking_probability"] for wi, r in zip(w, rows)),
                                               1 / sum(wi * wi / r["runs"] for wi, r in zip(w, rows)))[1],
           "all_settled": all(r["all_settled"] for r in rows),
           "mass_fraction": [sum(wi * r["mass_fraction"][k] for wi, r in zip(w, rows))
                             for k in range(len(rows[0]["mass_fraction"]))],
           "mass_fraction_rest": [sum(wi * r["mass_fraction_rest"][k] for wi, r in zip(w, rows))
                                  for k in range(len(rows[0]["mass_fraction_rest"]))],
           "remnant_runs": sum(r["remnant_runs"] for r in rows), "impact_offset": None,
           "second_runs": sum(r["second_runs"] for r in rows)}
    # The impact energy does not depend on b: the mixture weighted by runs.
    runs_w = [r["runs"] / avg["runs"] for r in rows]
    for name in ["impact_energy", "impact_energy_per_rolling"]:
        avg[name + "_mean"], avg[name + "_std"] = mixture(
            [r[name + "_mean"] for r in rows], [r[name + "_std"] for r in rows], runs_w)
    for name in ["m1_fraction", "m2_fraction", "largest_over_larger", "growth_efficiency"]:
        avg[name + "_mean"], avg[name + "_std"] = mixture(
            [r[name + "_mean"] for r in rows], [r[name + "_std"] for r in rows], w)
    mixture_over_rows_with(avg, w, rows, "remnant_runs", ["remnant_filling_factor", "transfer_mass",
                                                          "transfer_fraction"])
    mixture_over_rows_with(avg, w, rows, "second_runs", ["second_filling_factor", "second_radius"])
    return avg


def mixture_over_rows_with(avg, w, rows, count, names):
    """The mixture of `names` over the rows whose `count` is not 0, their
    weights renormalised; None where no row has any."""
    with_runs = [(wi, r) for wi, r in zip(w, rows) if r[count] > 0]
    for name in names:
        if not with_runs:
            avg[name + "_mean"] = avg[name + "_std"] = None
            continue
        total = sum(wi for wi, _ in with_runs)
        avg[name + "_mean"], avg[name + "_std"] = mixture(
            [r[name + "_mean"] for _, r in with_runs], [r[name + "_std"] for _, r in with_runs],
            [wi / total for wi, _ in with_runs])


def read_csv(path):
    with open(path) as f:
        lines = f.read().splitlines()
    if lines[0] != SCHEMA_LINE:
        fail(f"CSV line 1 is {lines[0]!r}, expected {SCHEMA_LINE!r}")
    if not lines[1].startswith("# study="):
        fail(f"CSV line 2 is {lines[1]!r}")
    rows = list(csv.DictReader(lines[2:]))
    header = lines[2].split(",")
    for name in ["grains", "grains_b", "mass_ratio", "speed", "impact_parameter", "runs", "sticking_probability", "settled_fraction",
                 "all_settled", "m1_fraction_mean",
                 "m1_fraction_std", "m2_fraction_mean", "largest_over_larger_mean", "growth_efficiency_mean",
                 "tau", "tau_err", "remnant_filling_factor_mean", "remnant_radius_mean", "transfer_mass_mean",
                 "mass_fraction_1_1", "mass_fraction_rest_1_1", "second_runs", "second_filling_factor_mean",
                 "second_radius_mean", "impact_energy_mean", "impact_energy_per_rolling_mean"]:
        if name not in header:
            fail(f"CSV header lacks {name}")
    return header, rows


def csv_value(text):
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


def main():
    if len(sys.argv) < 4:
        fail(__doc__)
    study_dir, csv_path, json_path = sys.argv[1:4]
    with open(json_path) as f:
        table = json.load(f)
    if table.get("schema") != "dustsim-outcome-table" or table.get("schema_version") != SCHEMA_VERSION:
        fail(f"JSON schema {table.get('schema')} version {table.get('schema_version')}")
    header, csv_rows = read_csv(csv_path)
    json_rows = table["rows"]
    if len(csv_rows) != len(json_rows):
        fail(f"CSV has {len(csv_rows)} rows, JSON {len(json_rows)}")

    results = runs_of(study_dir)
    bins = bins_for(max(r["grains"] for r in results))
    if [(b["low"], b["high"]) for b in table["size_bins"]] != bins:
        fail(f"size_bins {table['size_bins']}")
    groups = {}
    for r in results:
        p = per_run(r, bins)
        groups.setdefault(p["key"], {}).setdefault(p["b"], []).append(p)

    # The table's rows by (key, b), b None for the average.
    by_key = {}
    for crow, jrow in zip(csv_rows, json_rows):
        for name in header:
            if name.startswith("mass_fraction_") or name == "impact_parameter_values":
                continue
            close_or_equal = csv_value(crow[name]), jrow[name]
            a, b = close_or_equal
            if isinstance(b, (int, float)) and not isinstance(b, bool) and a is not None:
                close(a, b, f"CSV and JSON {name}", rel=1e-9)
            elif a != b and not (a is None and b == "") and not (a == "" and b is None):
                fail(f"CSV {name} = {a!r}, JSON {b!r}")
        key = (jrow["grains"], jrow["grains_b"], jrow["cluster_kind"], jrow["material"], jrow["filling_factor_target"],
               jrow["speed"])
        by_key[(key, jrow["impact_parameter"])] = jrow
        for k, f in enumerate(jrow["mass_fraction"]):
            close(float(crow[f"mass_fraction_{bins[k][0]}_{bins[k][1]}"]), f, "CSV and JSON mass_fraction", rel=1e-9)
        for k, f in enumerate(jrow["mass_fraction_rest"]):
            close(float(crow[f"mass_fraction_rest_{bins[k][0]}_{bins[k][1]}"]), f, "CSV and JSON mass_fraction_rest",
                  rel=1e-9)

    checked = 0
    sticking_values = set()
    for key, by_b in groups.items():
        rows_by_b = {b: expected_b_row(runs) for b, runs in by_b.items()}
        expected = [(b, row) for b, row in rows_by_b.items()] + [(None, expected_average(rows_by_b))]
        for b, exp in expected:
            got = by_key.get((key, b))
            if got is None:
                fail(f"no row for {key} b={b}")
            what = f"{key} b={b}"
            for name, value in exp.items():
                if name == "mass_fraction":
                    for k, (x, y) in enumerate(zip(got[name], value)):
                        close(x, y, f"{what} mass_fraction[{k}]")
                    close(sum(got[name]), 1.0, f"{what} mass fractions sum")
                elif name == "mass_fraction_rest":
                    for k, (x, y) in enumerate(zip(got[name], value)):
                        close(x, y, f"{what} mass_fraction_rest[{k}]")
                    # Without the two largest: 1 - (M1 + M2)/M.
                    close(sum(got[name]), 1.0 - got["m1_fraction_mean"] - got["m2_fraction_mean"],
                          f"{what} mass_fraction_rest sum", abs_tol=1e-9)
                else:
                    # A standard deviation of equal values (the impact energy's
                    # over a row's runs) is zero to the round-off of its mean.
                    mean_of = exp.get(name[:-4] + "_mean") if name.endswith("_std") else None
                    tol = max(1e-12, 1e-9 * abs(mean_of)) if mean_of else 1e-12
                    close(got[name], value, f"{what} {name}", abs_tol=tol)
            close(got["mass_ratio"], min(key[0], key[1]) / max(key[0], key[1]), f"{what} mass_ratio")
            # E_imp / (N E_break) with the row's E_break (one material and law per row).
            if got["break_energy"] is None:
                fail(f"{what}: no break_energy")
            runs = [r for rb, rs in by_b.items() if b is None or rb == b for r in rs]
            close(got["impact_energy_per_breaking_mean"],
                  mean([r["e_imp"] / (r["n"] * got["break_energy"]) for r in runs]),
                  f"{what} impact_energy_per_breaking_mean")
            sticking_values.add(got["sticking_probability"])
            checked += 1
    if checked != len(json_rows):
        fail(f"checked {checked} rows of {len(json_rows)}")

    if len(sys.argv) > 4:  # tau equals the report's (tau.csv: n, v, b, ..., tau, tau_err)
        with open(sys.argv[4]) as f:
            for t in csv.DictReader(f):
                b = None if t["b"] == "avg" else float(t["b"])
                matches = [r for (k, rb), r in by_key.items() if k[0] == int(t["n"]) and k[5] == float(t["v"])
                           and rb == b]
                if len(matches) != 1:
                    fail(f"tau.csv row n={t['n']} v={t['v']} b={t['b']}: {len(matches)} table rows")
                close(matches[0]["tau"], float(t["tau"]) if t["tau"] else None, f"tau at {t}", rel=1e-5)
                close(matches[0]["tau_err"], float(t["tau_err"]) if t["tau_err"] else None, f"tau_err at {t}",
                      rel=6e-3)
    print(f"outcome table: {checked} rows match {len(results)} results.json files "
          f"(sticking probabilities {sorted(sticking_values)})")


if __name__ == "__main__":
    main()
