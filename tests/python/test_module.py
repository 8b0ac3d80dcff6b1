"""The Python module against the command line and the files it writes.

Usage: test_module.py DUSTSIM_BINARY WORK_DIR   (PYTHONPATH holds <build>/python)

Each check compares the module with the CLI (same numbers, same messages) or
with a closed property (array shapes, the filling factor's target, the GIL
released while the engine runs, Ctrl-C stopping a run with a checkpoint that
resumes to the same outcome as a run never stopped).
"""
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import warnings

import numpy as np

import dustsim

DUSTSIM, WORK = sys.argv[1], pathlib.Path(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
WORK.mkdir(parents=True)

# A small, quick collision (2 x 150 grains, 2e4 steps).
SMALL = {"collision": {"grains": 150, "filling_factor": 0.17, "speed": 5.0, "duration": 1e-6, "box": 2e-4},
         "run": {"stop_when_settled": False}, "output": {"thermo_every": 2000, "pictures": False}}
SMALL_SET = ["n=150", "phi=0.17", "v=5", "t_end=1e-6", "box=2e-4", "run.stop_when_settled=false",
             "output.thermo_every=2000", "output.pictures=false"]

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def cli(*args):
    return subprocess.run([DUSTSIM, *args], capture_output=True, text=True, timeout=300)


def test_material():
    m = dustsim.material("silica")
    ref = json.loads(cli("material", "--json").stdout)
    check(m == {**ref, "code": m["code"]}, "material('silica') is `dustsim material --json`")
    check(abs(m["rolling_energy"] - ref["rolling_energy"]) == 0 and m["material"]["preset"] == "silica",
          "material constants: rolling energy and preset")
    changed = dustsim.material("silica", set="material.surface_energy=0.05")
    check(abs(changed["adhesion_force"] / m["adhesion_force"] - 2.0) < 1e-12,
          "set= overrides a key: f_adh = 4 pi gamma R_red doubles with gamma")
    ice = dustsim.material("ice")
    ref_ice = json.loads(cli("material", "--preset", "ice", "--json").stdout)
    check(ice == {**ref_ice, "code": ice["code"]} and ice["model"]["time_step"] == 5e-12,
          "material('ice') is `dustsim material --preset ice --json`, with the preset's 5 ps time step")


def test_grow():
    c = dustsim.grow(grains=300, filling_factor=0.2, seed=3)
    ref = json.loads(cli("grow", "--n", "300", "--phi", "0.2", "--seed", "3", "--json").stdout)
    check(c["positions"].shape == (300, 3) and c["radii"].shape == (300,), "grow: (n, 3) positions, (n) radii")
    check(c["filling_factor"] == ref["filling_factor"] and c["contacts"] == ref["contacts"],
          "grow: the same cluster as `dustsim grow` (filling factor, contacts)")
    check(abs(c["filling_factor"] - 0.2) < 0.01, f"grow: filling factor {c['filling_factor']:.4f} near 0.2")
    centre = c["positions"].mean(axis=0)
    check(np.linalg.norm(centre) < 1e-3 * c["radius"], "grow: centred on its centre of mass")


def test_errors():
    for bad, key in ((["v=-1"], "collision.speed"), (["collision.boundary=\"walls\""], "collision.boundary")):
        message = cli("collide", "--set", *bad).stderr.strip().removeprefix("dustsim: error: ")
        try:
            dustsim.collide(set=bad, out=WORK / "bad")
            check(False, f"{bad}: raises InputError")
        except dustsim.InputError as e:
            check(isinstance(e, ValueError) and str(e) == message and key in str(e),
                  f"{bad}: InputError with the CLI's message ({message})")
    try:
        dustsim.collide({"collision": {"speeed": 3}}, out=WORK / "bad")
        check(False, "unknown key raises")
    except dustsim.InputError as e:
        check("speeed" in str(e), f"unknown key named: {e}")
    try:
        dustsim.load_run(WORK / "missing")
        check(False, "load_run of a missing folder raises")
    except FileNotFoundError as e:
        check("results.json" in str(e), "load_run: a folder without results.json is named")
    damaged = WORK / "damaged"
    damaged.mkdir(exist_ok=True)
    (damaged / "results.json").write_text('{"n1": 12,')
    try:
        dustsim.load_run(damaged)
        check(False, "load_run of a damaged results.json raises")
    except dustsim.InputError as e:
        check(str(damaged / "results.json") in str(e) and "not valid JSON" in str(e),
              f"load_run: a damaged results.json is named: {e}")
    (WORK / "damaged.json").write_bytes(b"\xff\xfe{")
    try:
        dustsim.read_table(WORK / "damaged.json")
        check(False, "read_table of a non-UTF-8 JSON file raises")
    except dustsim.InputError as e:
        check("damaged.json" in str(e), f"read_table: a non-UTF-8 file is named: {e}")
    for key, value in (("collision.grains", 2**70), ("collision.seed", 2**64)):
        try:
            dustsim.config(set={key: value})
            check(False, f"{key} = {value} raises")
        except dustsim.InputError as e:
            check(key in str(e) and "2^63 - 1" in str(e), f"{key} = {value}: the range is named: {e}")


def test_collide_and_load():
    rows = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = dustsim.collide(SMALL, out=WORK / "py", progress=rows.append)
    unsettled = [w for w in caught if issubclass(w.category, dustsim.UnsettledWarning)]
    check(not r["settled"] and len(unsettled) == 1 and "had not settled" in str(unsettled[0].message),
          f"collide: a run that never settled warns with UnsettledWarning ({[str(w.message) for w in caught]})")
    shown = cli("collide", "--set", *SMALL_SET, "--out", str(WORK / "cli"), "--quiet")
    check("dustsim: warning: the outcome had not settled by the end of the run, t = 1e-06 s (" in shown.stderr,
          f"the CLI warns of the unsettled verdict: {shown.stderr!r}")
    ref = json.loads((WORK / "cli" / "results.json").read_text())
    check(ref["verdict_warning"] == r["verdict_warning"], "results.json carries the warning")
    again = dustsim.analyze(WORK / "py" / "final.grains")
    check(all(again[k] == r[k] for k in ("n1", "n2", "contacts", "fragment_sizes")),
          "analyze(final.grains) gives the run's own outcome")
    # A short run needs no settle key: the default window longer than the run is no error.
    short = dustsim.collide({**SMALL, "run": {}}, out=WORK / "py-short")
    check(short["settle"]["window"] == 1e-5 and short["end_reason"] == "t_end" and not short["settled"],
          "collide: a run shorter than the default settle window runs to its end, unsettled")
    same = all(r[k] == ref[k] for k in ("n1", "n2", "contacts", "fragment_sizes", "filling_factor", "energies"))
    check(same, "collide(dict) gives the CLI's outcome and energies, bit for bit")
    check(len(rows) == 11 and rows[-1]["step"] == rows[-1]["total_steps"] == 20000,
          f"progress called at every time-series row ({len(rows)} rows)")
    check(rows[0]["eta_seconds"] is None and rows[-1]["eta_seconds"] == 0.0
          and all(b["wall_seconds"] >= a["wall_seconds"] >= 0 for a, b in zip(rows, rows[1:])),
          "progress rows carry the wall time and the time left")
    for bad in ({"progress": 5}, {"progress": "bars"}, {"resume": "yes"}):
        try:
            dustsim.collide(SMALL, out=WORK / "py-bad", **bad)
            check(False, f"collide({bad}) raises")
        except TypeError as e:
            check("collide(): " + next(iter(bad)) in str(e), f"collide({bad}): TypeError naming the argument: {e}")
    check(not (WORK / "py-bad").exists(), "a refused argument writes nothing")
    bar = subprocess.run([sys.executable, "-c",
                          "import warnings, dustsim; warnings.simplefilter('ignore');"
                          f"dustsim.collide({SMALL!r}, out={str(WORK / 'py-bar')!r}, progress='bar')"],
                         capture_output=True, text=True, timeout=300)
    check(bar.returncode == 0 and ("20000" in bar.stderr or "20.0k" in bar.stderr),
          f"progress='bar' shows the steps on stderr: {bar.stderr[-200:]!r}")
    run = dustsim.load_run(r["run_dir"])
    ts = run["timeseries"]
    check(len(ts["step"]) == 11 and np.all(np.asarray(ts["step"])[1:] > np.asarray(ts["step"])[:-1]),
          "load_run: the time series, one row per thermo step")
    check(all(np.asarray(ts[c]).dtype == np.int64 for c in ("step", "contacts", "fragments", "largest_fragment"))
          and np.asarray(ts["time"]).dtype == np.float64, "load_run: counts as int64, times as float64")
    from dustsim.runs import _typed  # the reader's typing without pandas
    typed = [_typed(["1", "-2"]), _typed(["true", "false"]), _typed(["1.5", ""]), _typed(["a", "1"])]
    check(typed[0].dtype == np.int64 and typed[1].dtype == bool and typed[2].dtype == np.float64
          and np.isnan(typed[2][1]) and typed[3].dtype.kind == "U",
          "without pandas: ints, bools, NaN for an empty number, strings otherwise")
    final = run["final"]
    check(final["position"].shape == (300, 3) and final["mass"].shape == (300,), "load_run: the final state's arrays")
    check(sorted(np.unique(final["origin"]).tolist()) == [0, 1], "load_run: grains keep their original cluster")
    check(final["metadata"]["kind"] == "state" and final["metadata"]["step"] == 20000, "load_run: state metadata")


def test_write_grains_and_clusters():
    a, b = dustsim.grow(grains=100, filling_factor=0.15, seed=1), dustsim.grow(grains=100, filling_factor=0.15, seed=2)
    dustsim.write_grains(WORK / "a.grains", a)
    back = dustsim.read_grains(WORK / "a.grains")
    check(np.array_equal(back["position"], a["positions"]) and np.array_equal(back["radius"], a["radii"])
          and back["metadata"]["kind"] == "cluster" and back["metadata"]["density"] == 2000.0,
          "write_grains: a grown cluster reads back bit for bit, with its material's density")
    cli("grow", "--n", "100", "--phi", "0.15", "--seed", "2", "--out", str(WORK / "b-cli.grains"))
    cli("grow", "--n", "100", "--phi", "0.15", "--seed", "1", "--out", str(WORK / "a-cli.grains"))
    tiny = {"collision": {"duration": 4e-7, "speed": 20.0}, "output": {"pictures": False, "dumps": False}}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", dustsim.UnsettledWarning)
        arrays = dustsim.collide(tiny, clusters=(a, b))
        files = dustsim.collide(tiny, set={"collision": {"cluster_a": str(WORK / "a-cli.grains"),
                                                         "cluster_b": str(WORK / "b-cli.grains")}})
    check(all(arrays[k] == files[k] for k in ("n1", "n2", "contacts", "fragment_sizes", "energies")),
          "collide(clusters=(a, b)) from arrays is the collision of the CLI's cluster files, bit for bit")
    try:
        dustsim.write_grains(WORK / "bad.grains", {"position": np.zeros((3, 2)), "radius": [1e-6] * 3})
        check(False, "write_grains with (3, 2) positions raises")
    except dustsim.InputError as e:
        check("position" in str(e) and "(3, 3)" in str(e), f"write_grains names the bad array: {e}")
    check(not (WORK / "bad.grains").exists(), "a refused write_grains writes nothing")


def test_gil_released():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=count)
    t.start()
    started = time.monotonic()
    dustsim.collide({**SMALL, "collision": {**SMALL["collision"], "duration": 4e-6}}, out=WORK / "gil")
    elapsed = time.monotonic() - started
    stop.set()
    t.join()
    during = [x for x in ticks if started < x < started + elapsed]
    # With the GIL held for the run, the thread could not tick at all.
    check(elapsed > 0.2 and len(during) > 0.3 * elapsed / 0.005,
          f"the GIL is released while the engine runs ({len(during)} ticks in {elapsed:.2f} s)")


def interrupted_growth(call):
    """Runs `call` (Python code that grows clusters) in a child Python and
    sends SIGINT a second into the growth, once the import is done (on a
    loaded machine it can take seconds, and a signal then interrupts the
    import instead). The child prints whether it got KeyboardInterrupt, with
    Python's own SIGINT handler back, and what its run folder `out` holds.
    Returns its exit status, output, error output and the seconds from the
    signal to its end."""
    code = ("import os, signal, tempfile, dustsim\n"
            "before = signal.getsignal(signal.SIGINT)\n"
            "out = os.path.join(tempfile.mkdtemp(), 'run')\n"
            "print('growing', flush=True)\n"
            "try:\n"
            f"    {call}\n"
            "except KeyboardInterrupt as e:\n"
            "    print('interrupted:', e, signal.getsignal(signal.SIGINT) is before, flush=True)\n"
            "    print('left:', os.listdir(out) if os.path.exists(out) else [], flush=True)\n")
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    child.stdout.readline()
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    sent = time.monotonic()
    out, err = child.communicate(timeout=60)
    return child.returncode, out, err, time.monotonic() - sent


def test_grow_interrupt():
    """Ctrl-C during grow(): KeyboardInterrupt within a second or two, and
    Python's own SIGINT handler back afterwards."""
    status, out, err, took = interrupted_growth("dustsim.grow(grains=3000000)")
    check(status == 0 and "interrupted: interrupted by signal 2 while growing a cluster True" in out
          and took < 5.0, f"grow() stops on Ctrl-C in {took:.1f} s with KeyboardInterrupt ({out!r} {err[-200:]!r})")


def test_collide_growth_interrupt():
    """Ctrl-C while collide() grows its clusters, before the first step:
    KeyboardInterrupt within a few seconds, nothing left in the run folder,
    Python's own SIGINT handler back afterwards."""
    status, out, err, took = interrupted_growth(
        "dustsim.collide({'collision': {'grains': 3000000, 'boundary': 'open'}}, out=out)")
    check(status == 0 and "interrupted: interrupted by signal 2 while growing a cluster True" in out
          and "left: []" in out and took < 5.0,
          f"collide() stops on Ctrl-C during growth in {took:.1f} s with KeyboardInterrupt ({out!r} {err[-200:]!r})")


def test_interrupt_and_resume():
    # About 3 s of running (1 s per 2e-5 s on the development machine): the
    # signal at 1 s comes mid-run.
    cfg = {**SMALL, "collision": {**SMALL["collision"], "duration": 6e-5},
           "output": {"thermo_every": 2000, "pictures": False, "checkpoint_every": 0}}
    out = WORK / "interrupted"
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    try:
        dustsim.collide(cfg, out=out)
        check(False, "Ctrl-C raises KeyboardInterrupt")
        return
    except KeyboardInterrupt:
        waited = time.monotonic() - started
        check(waited < 10, f"Ctrl-C stops the run as KeyboardInterrupt within {waited:.1f} s")
    check((out / "checkpoint.bin").exists(), "the interrupted run wrote its checkpoint")
    resumed = dustsim.collide(out=out, resume=True)
    whole = dustsim.collide(cfg, out=WORK / "uninterrupted")
    check(all(resumed[k] == whole[k] for k in ("n1", "n2", "contacts", "fragment_sizes", "energies")),
          "resumed after Ctrl-C: the outcome of the run never stopped, bit for bit")
    try:
        def fail(row):
            if row["step"] >= 4000:
                raise RuntimeError("stop here")
        dustsim.collide(cfg, out=WORK / "callback", progress=fail)
        check(False, "an exception in the callback reaches the caller")
    except RuntimeError as e:
        check(str(e) == "stop here", "an exception in the callback stops the run and reaches the caller")


def test_run_folder():
    # A miss in time: 2000 steps at 1 m/s, the clusters never meet.
    tiny = {"collision": {"grains": 60, "filling_factor": 0.15, "speed": 1.0, "duration": 1e-7},
            "run": {"stop_when_settled": False}, "output": {"pictures": False, "dumps": False}}
    out = WORK / "folder"
    r = dustsim.collide(tiny, out=out)
    check(r["outcome"] == "no contact", f"clusters that never touched: outcome {r['outcome']!r}")
    before = (out / "results.json").read_text()
    try:
        dustsim.collide(tiny, out=out, set="seed=3")
        check(False, "a folder holding another run is refused")
    except dustsim.InputError as e:
        check("holds another run's files" in str(e) and (out / "results.json").read_text() == before,
              f"a folder holding another run is refused, its results kept: {e}")
    r = dustsim.collide(tiny, out=out, set="seed=3", overwrite=True)
    check(r["config"]["collision"]["seed"] == 3, "overwrite=True replaces the earlier run")
    # A failed run into a temporary folder leaves none behind.
    temp = pathlib.Path(tempfile.gettempdir())
    made_before = set(temp.glob("dustsim-collide-*"))
    try:
        dustsim.collide({"collision": {"duration": 1e-12}})
        check(False, "zero steps are refused")
    except dustsim.InputError as e:
        check("less than half a time step" in str(e), f"zero steps are refused: {e}")
    check(set(temp.glob("dustsim-collide-*")) == made_before, "a failed collide(out=None) leaves no temporary folder")
    try:
        dustsim.collide(config=str(WORK))
        check(False, "a folder as the configuration file is refused")
    except dustsim.InputError as e:
        check("a folder" in str(e) and str(WORK) in str(e), f"a folder as the configuration file is named: {e}")


def test_load_study():
    study = WORK / "study"
    for v in (3.0, 6.0):
        job = study / "jobs" / f"v{v:g}"
        dustsim.collide({**SMALL, "collision": {**SMALL["collision"], "speed": v}}, out=job)
    table = dustsim.load_study(study)
    speeds = sorted(list(table["speed"]))
    check(speeds == [3.0, 6.0] and len(table["n1"]) == 2, "load_study: one row per run, with its speed")
    for job, n1 in zip(list(table["job"]), list(table["n1"])):
        ref = json.loads((study / "jobs" / job / "results.json").read_text())
        check(n1 == ref["n1"], f"load_study: {job}'s N1 is its results.json's")
    if hasattr(table, "attrs"):
        units = table.attrs.get("units", {})
        numeric = [c for c in table.columns if np.issubdtype(table[c].dtype, np.number)]
        check(units.get("speed") == "m/s" and units.get("cluster_radius") == "m" and
              all(c in units for c in numeric), f"load_study: attrs['units'] names every numeric column ({units})")


TINY_STUDY = """
[study]
name = "tiny"
seeds = 2
[vary]
v = [3.0, 40.0]
b = [0.0, 0.5]
[config.collision]
grains = 150
filling_factor = 0.17
duration = 1e-6
box = 2e-4
[config.run]
stop_when_settled = false
[config.output]
pictures = false
dumps = false
thermo_every = 5000
"""


def test_read_table():
    (WORK / "tiny.toml").write_text(TINY_STUDY)
    study = WORK / "tiny"
    done = cli("sweep", str(WORK / "tiny.toml"), "--out", str(study), "--parallel", "2")
    check(done.returncode == 0, f"the tiny study runs ({done.stderr.strip()[-200:]})")
    for fmt in ("csv", "json"):
        made = cli("table", str(study), "--format", fmt, "--out", str(WORK / f"table.{fmt}"))
        check(made.returncode == 0, f"dustsim table --format {fmt} ({made.stderr.strip()})")
    csv_table = dustsim.read_table(WORK / "table.csv")
    json_table = dustsim.read_table(WORK / "table.json")
    check(json_table["schema"] == "dustsim-outcome-table" and json_table["schema_version"] == 5,
          "read_table(json): the schema and its version")
    runs = dustsim.load_study(study)
    rows = json_table["rows"]
    per_b = [r for r in rows if not r["averaged_over_b"]]
    check(len(per_b) == 4 and len(rows) == 6, f"one row per (v, b) and one per v averaged over b ({len(rows)} rows)")
    speeds, bs, outcomes, n1s = (list(runs[k]) for k in ("speed", "impact_parameter", "outcome", "n1"))
    for r in per_b:
        mine = [i for i in range(len(speeds)) if speeds[i] == r["speed"] and bs[i] == r["impact_parameter"]]
        sticking = sum(outcomes[i] == "sticking" for i in mine) / len(mine)
        m1 = float(np.mean([n1s[i] / 300 for i in mine]))
        check(r["runs"] == len(mine) == 2 and abs(r["sticking_probability"] - sticking) < 1e-12 and
              abs(r["m1_fraction_mean"] - m1) < 1e-9,
              f"table row speed = {r['speed']:g}, b = {r['impact_parameter']:g}: runs, sticking probability, "
              f"N1/2N of its runs")
    check(csv_table["averaged_over_b"].dtype == bool and csv_table["runs"].dtype == np.int64
          and csv_table["impact_parameter"].dtype == np.float64 and csv_table["impact_parameter"].isna().sum() > 0,
          "read_table(csv): bools, ints, and NaN for an empty cell (impact_parameter on averages)")
    units = csv_table.attrs["units"]
    check(units["speed"] == "m/s" and units["impact_energy_mean"] == "J" and units["mass_fraction_1_1"] == "1"
          and units["grains"] == "grains" and csv_table.attrs["schema_version"] == 5,
          f"read_table(csv): the columns' units in attrs ({ {k: units[k] for k in list(units)[:8]} })")
    made = cli("table", str(study), "--units", "cgs", "--out", str(WORK / "table-cgs.csv"))
    cgs = dustsim.read_table(WORK / "table-cgs.csv")
    check(made.returncode == 0 and cgs.attrs["units"]["speed"] == "cm/s"
          and np.allclose(cgs["speed"], 100 * csv_table["speed"]), "read_table(csv): a CGS table's units")
    # A table of schema 4: the old header, read under schema 5's names.
    lines = (WORK / "table.csv").read_text().splitlines()
    old_names = {new: old for old, new in dustsim.names.TABLE_COLUMNS_BEFORE_5.items()}
    lines[0] = lines[0].replace("schema_version=5", "schema_version=4")
    lines[2] = ",".join(old_names.get(c, c) for c in lines[2].split(","))
    (WORK / "table-v4.csv").write_text("\n".join(lines) + "\n")
    v4 = dustsim.read_table(WORK / "table-v4.csv")
    check("v" in lines[2].split(",") and list(v4.columns) == list(csv_table.columns)
          and v4["speed"].equals(csv_table["speed"]) and v4.attrs["schema_version"] == 4,
          "read_table: a schema-4 CSV table under schema 5's names")
    column = list(csv_table["sticking_probability"])
    check(np.allclose(column, [r["sticking_probability"] for r in rows], rtol=1e-9),
          "read_table(csv): the same column as the JSON table")


def test_examples():
    examples = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"
    env = {**os.environ, "MPLBACKEND": "Agg", "DUSTSIM": DUSTSIM}
    runs = [[str(examples / "collide_and_plot.py"), "--n", "150", "--t-end", "2e-6", "--out", str(WORK / "example"),
             "--png", str(WORK / "collision.png")],
            [str(examples / "sticking_table.py"), str(WORK / "tiny"), "--png", str(WORK / "sticking.png")]]
    for args in runs:
        done = subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env, timeout=300)
        png = pathlib.Path(args[args.index("--png") + 1])
        check(done.returncode == 0 and png.stat().st_size > 10000 if png.exists() else False,
              f"examples/python/{pathlib.Path(args[0]).name} runs and plots ({done.stderr.strip()[-300:]})")


for test in (test_material, test_grow, test_errors, test_collide_and_load, test_write_grains_and_clusters,
             test_gil_released, test_grow_interrupt, test_collide_growth_interrupt,
             test_interrupt_and_resume, test_run_folder, test_load_study, test_read_table, test_examples):
    print(f"-- {test.__name__}")
    test()

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
