"""What the package does by running the dustsim program itself: studies
(`dustsim sweep`), outcome tables (`dustsim table`) and the analysis of a
saved state (`dustsim analyze`), docs/python.md."""
from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
from typing import Any, Optional, Union

from . import _dustsim, _paths

PathLike = Union[str, "os.PathLike[str]"]


def executable() -> str:
    """The dustsim program: $DUSTSIM if set, else the one built or installed
    with this package (<build>/dustsim, or P/bin/dustsim for a package
    installed under the prefix P), else `dustsim` on PATH."""
    if os.environ.get("DUSTSIM"):
        return os.environ["DUSTSIM"]
    beside = (pathlib.Path(__file__).parent / _paths.EXECUTABLE).resolve()
    if beside.is_file() and os.access(beside, os.X_OK):
        return str(beside)
    on_path = shutil.which("dustsim")
    if on_path:
        return on_path
    raise FileNotFoundError(f"the dustsim program: not at {beside} (beside the package), not on PATH; "
                            "set DUSTSIM to its path")


def _run(args: list[str]) -> subprocess.CompletedProcess[str]:
    """Runs dustsim with args; its input errors (exit 2) raise InputError with
    its message, any other failure RuntimeError."""
    done = subprocess.run([executable(), *args], capture_output=True, text=True)
    if done.returncode == 0:
        return done
    message = done.stderr.strip().removeprefix("dustsim: error: ")
    if done.returncode == 2:
        raise _dustsim.InputError(message)
    raise RuntimeError(f"dustsim {' '.join(args)}: exit status {done.returncode}: {message}")


def sweep(study: PathLike, out: Optional[PathLike] = None, quick: bool = False, parallel: Optional[int] = None,
          threads_per_job: int = 1, report: bool = False) -> dict[str, Any]:
    """Runs (or resumes) a study file with `dustsim sweep` into the folder
    `out` (default runs/<study name>[-quick]); returns its summary (the
    `--json` output: jobs run, skipped, failed, the folder)."""
    import json
    args = ["sweep", os.fspath(study), "--json", "--threads-per-job", str(threads_per_job)]
    if out is not None:
        args += ["--out", os.fspath(out)]
    if quick:
        args.append("--quick")
    if parallel is not None:
        args += ["--parallel", str(parallel)]
    if report:
        args.append("--report")
    return json.loads(_run(args).stdout)


def table(study_dir: PathLike, out: Optional[PathLike] = None, format: str = "json",
          skip_damaged: bool = False, units: str = "si") -> Any:
    """The outcome table of a study folder (docs/tables.md), written by
    `dustsim table` to `out` (default STUDY_DIR/report/outcome_table.<format>)
    and read back with read_table: a dict (json) or a DataFrame (csv).
    units: "si" or "cgs" (cm, g, erg, cm/s for the dimensional columns)."""
    from .runs import read_table
    if format not in ("csv", "json"):
        raise _dustsim.InputError(f"format = {format!r}: must be \"csv\" or \"json\"")
    if units not in ("si", "cgs"):
        raise _dustsim.InputError(f"units = {units!r}: must be \"si\" or \"cgs\"")
    target = pathlib.Path(out) if out is not None else pathlib.Path(study_dir, "report", f"outcome_table.{format}")
    if out is None and pathlib.Path(study_dir, "jobs").is_dir():
        target.parent.mkdir(exist_ok=True)  # where `dustsim report` also writes
    args = ["table", os.fspath(study_dir), "--format", format, "--units", units, "--out", str(target)]
    if skip_damaged:
        args.append("--skip-damaged")
    _run(args)
    return read_table(target)


def analyze(state: PathLike, frame: Optional[int] = None, out: Optional[PathLike] = None,
            set: Optional[list[str]] = None) -> dict[str, Any]:
    """The outcome analysis of a saved state, as `dustsim analyze --json`
    gives it: a grain file (a run's final.grains) or a LAMMPS text dump
    (dustsim's snapshots, trajectory.dump, LAMMPS's own `dump custom`), of
    which `frame` picks one (0-based; default the last). out: also write
    analysis.json, a dump and pictures there. set: "key=value" overrides
    (the material and time step, for a dump without masses)."""
    import json
    args = ["analyze", os.fspath(state), "--json"]
    if frame is not None:
        if isinstance(frame, bool) or not isinstance(frame, int):
            raise TypeError(f"analyze(): frame must be an int or None, not {type(frame).__name__} {frame!r}")
        args += ["--frame", str(frame)]
    if out is not None:
        args += ["--out", os.fspath(out)]
    for override in set or []:
        args += ["--set", override]
    return json.loads(_run(args).stdout)

