"""dustsim from Python: materials, cluster growth, collisions, and reading runs
and studies back (docs/python.md).

    import dustsim
    dustsim.material("silica")["rolling_energy"]           # J
    c = dustsim.grow(grains=1000, filling_factor=0.2)      # c["positions"]: (n, 3) m
    r = dustsim.collide({"collision": {"grains": 500, "speed": 5.0}}, out="runs/py")
    run = dustsim.load_run("runs/py")                        # results, time series, states
    df = dustsim.load_study("runs/phase-diagram-quick")      # one row per run

Configuration is what the command line takes: a TOML file (its path), a dict
of sections ({"collision": {"speed": 5.0}}), and key=value overrides in
`set` ("v=5", "collision.speed=5", "material.surface_energy=0.1"): later
ones win, as with `dustsim collide --config F --set K=V`. Units are SI.

Errors in the input raise dustsim.InputError (a ValueError) with the command
line's message; a run whose state becomes unphysical raises
dustsim.SimulationError. Ctrl-C stops a collision cleanly (a checkpoint is
written, `collide(..., resume=True)` continues it) and raises
KeyboardInterrupt.
"""
from __future__ import annotations

import json
import os
import tempfile
import warnings
from typing import Any, Optional, Union

from . import _dustsim
from ._dustsim import InputError, SimulationError
from .interpolate import outcome_at
from .names import new_arguments
from .programs import analyze, executable, sweep, table
from .progress import Progress, reporter
from .runs import load_run, load_study, read_grains, read_table, write_grains

InputError.__module__ = SimulationError.__module__ = "dustsim"
__version__ = _dustsim.__version__
__all__ = ["material", "config", "grow", "collide", "load_run", "load_study", "read_grains", "read_table",
           "write_grains", "sweep", "analyze", "table", "outcome_at", "executable", "InputError", "SimulationError", "UnsettledWarning"]

# A configuration: a TOML file's path, or a dict of sections ({"collision": {"speed": 5}}).
Config = Union[str, "os.PathLike[str]", dict[str, Any]]
# Overrides: "key=value" texts, or a dict of sections or full keys.
Overrides = Union[str, list[str], dict[str, Any]]


class UnsettledWarning(UserWarning):
    """A collision's verdict on a run that ended before its outcome settled
    (results["settled"] is False): it may still change with a longer
    collision.duration. Filter it as any warning, e.g.
    warnings.simplefilter("error", dustsim.UnsettledWarning)."""


def _toml_value(value):
    """A Python value as a TOML value for a key=value override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string for any text
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise InputError(f"{value!r}: a configuration value must be a bool, number, string or list of them")


def _overrides(sections, prefix=""):
    """{"collision": {"speed": 5}} -> ["collision.speed=5"]."""
    out = []
    for key, value in sections.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out += _overrides(value, name + ".")
        else:
            out.append(f"{name}={_toml_value(value)}")
    return out


def _sources(config, set):
    """(TOML file or None, overrides) from a path or dict and `set`."""
    if set is None:
        set = []
    elif isinstance(set, str):
        set = [set]
    elif isinstance(set, dict):
        set = _overrides(set)
    if config is None:
        return None, list(set)
    if isinstance(config, dict):
        return None, _overrides(config) + list(set)
    return os.fspath(config), list(set)


def config(config: Optional[Config] = None, set: Optional[Overrides] = None) -> dict[str, Any]:
    """The resolved configuration (defaults <- file or dict <- set), every key."""
    return json.loads(_dustsim.resolved_config(*_sources(config, set)))


def material(preset: str = "silica", config: Optional[Config] = None,
             set: Optional[Overrides] = None) -> dict[str, Any]:
    """A material's parameters, its law's derived constants (docs/model.md) and
    what two-grain runs of the law measure: the dict `dustsim material --json`
    prints. `preset` names a material preset; `set` overrides single keys."""
    file, overrides = _sources(config, set)
    return json.loads(_dustsim.material_report(file, [f'material.preset="{preset}"'] + overrides))


def grow(grains: Optional[int] = None, filling_factor: Optional[float] = None, seed: Optional[int] = None,
         cluster_kind: Optional[str] = None, cluster_radius: Optional[float] = None, config: Optional[Config] = None,
         set: Optional[Overrides] = None, **old_names: Any) -> dict[str, Any]:
    """A cluster as `dustsim grow --json` describes it, plus its grains:
    "positions" (n, 3) [m] and "radii" (n) [m], and "grains" (every per-grain
    array: position, velocity, spin, radius, mass, id, origin).

    The arguments are the collision.* keys of the same names: grains;
    filling_factor, the target; cluster_kind: random, bpca, bcca, bam1, bam2
    or compact; cluster_radius: the fixed cluster radius R [m] (random
    clusters). The old names n, phi, kind and radius still work, with a
    DeprecationWarning (dustsim.names)."""
    given = new_arguments("grow", old_names, {"grains": grains, "filling_factor": filling_factor,
                                              "cluster_kind": cluster_kind, "cluster_radius": cluster_radius})
    file, overrides = _sources(config, set)
    for key, value in (("grains", given["grains"]), ("filling_factor", given["filling_factor"]), ("seed", seed),
                       ("cluster_kind", given["cluster_kind"]), ("cluster_radius", given["cluster_radius"])):
        if value is not None:
            overrides.append(f"collision.{key}={_toml_value(value)}")
    report, arrays = _dustsim.grow(file, overrides)
    out = json.loads(report)
    out["grains"] = arrays
    out["positions"] = arrays["position"]
    out["radii"] = arrays["radius"]
    return out


def collide(config: Optional[Config] = None, out: Optional[Union[str, "os.PathLike[str]"]] = None,
            set: Optional[Overrides] = None, progress: Progress = None, resume: bool = False,
            overwrite: bool = False, clusters: Optional[tuple[dict[str, Any], dict[str, Any]]] = None
            ) -> dict[str, Any]:
    """One collision with every output file in the run folder `out` (a new
    temporary folder if None, removed again if the run fails before writing
    anything); returns results.json as a dict, with "run_dir".

    progress: called as progress(row) at every time-series row, with the row
    as a dict (step, total_steps, time, energies [J], contacts, fragments,
    largest_fragment, wall_seconds since the call, eta_seconds: the time
    left at the rate so far, None at the first row); an exception in it
    stops the run (checkpoint written) and reaches the caller. "bar": a
    progress bar (tqdm's if python3-tqdm is installed, else a line on stderr).
    clusters: the two partners as arrays (what grow() or read_grains()
    return, or any dict write_grains takes) instead of growing them: they are
    written to temporary grain files given as collision.cluster_a and
    cluster_b (docs/collision.md), removed after the call; the run folder's
    initial.grains keeps them as placed. resume: continue the run in `out` from its
    checkpoint, with the folder's own config.toml (config must be None; `set`
    may change only collision.duration, engine.threads and output.* keys).
    overwrite: a folder `out` that holds another run's files is refused
    unless this is true, which removes those files first. A resumed
    checkpoint that predates trajectory records gives a warning
    (results["warnings"]). A run that ended before its outcome settled gives
    an UnsettledWarning (results["verdict_warning"]). The engine runs with
    the GIL released."""
    for name, flag in (("resume", resume), ("overwrite", overwrite)):
        if not isinstance(flag, bool):
            raise TypeError(f"collide(): {name} must be True or False, not {type(flag).__name__} {flag!r}")
    report = reporter(progress)
    if clusters is not None and (resume or len(clusters) != 2):
        raise InputError("clusters: two partners (a, b) for a new run; a resumed run continues from its "
                         "checkpoint")
    if resume:
        if out is None or config is not None or overwrite:
            raise InputError(f"resume = true: continues the run folder `out` with its own config.toml; "
                             f"config and overwrite do not apply (out = {out!r})")
        file, overrides = _sources(None, set)
    else:
        file, overrides = _sources(config, set)
    made = out is None
    if made:
        out = tempfile.mkdtemp(prefix="dustsim-collide-")
    out = os.fspath(out)
    inputs = tempfile.TemporaryDirectory(prefix="dustsim-clusters-") if clusters is not None else None
    try:
        if inputs is not None:
            for name, grains in zip("ab", clusters):
                path = os.path.join(inputs.name, f"cluster-{name}.grains")
                write_grains(path, grains)
                overrides.append(f"collision.cluster_{name}={json.dumps(path)}")
        result = json.loads(_dustsim.collide(file, overrides, out, resume, overwrite, report))
    except BaseException:
        if made and not os.listdir(out):
            os.rmdir(out)
        raise
    finally:
        if inputs is not None:
            inputs.cleanup()
    for w in result.get("warnings", []):
        warnings.warn(w, stacklevel=2)
    if result.get("verdict_warning"):
        warnings.warn(result["verdict_warning"], UnsettledWarning, stacklevel=2)
    result["run_dir"] = out
    return result
