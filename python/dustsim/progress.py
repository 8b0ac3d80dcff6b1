"""Progress of a collision in Python: each time-series row with the wall
time and an estimate of the time left, and a progress bar (tqdm's where
python3-tqdm is installed, else a line on stderr)."""
from __future__ import annotations

import sys
import time
from typing import Any, Callable, Optional, Union

Row = dict[str, Any]
Progress = Union[None, str, Callable[[Row], None]]


class Timed:
    """Calls report(row) with two keys added: "wall_seconds", the time since
    the collision was started (the set-up included), and "eta_seconds", the
    steps left at the rate of the steps since the first row (None until a
    second row has come)."""

    def __init__(self, report: Callable[[Row], None]):
        self._report = report
        self._start = time.monotonic()
        self._first: Optional[tuple[float, int]] = None  # (time, step) of the first row

    def __call__(self, row: Row) -> None:
        now = time.monotonic()
        if self._first is None:
            self._first = (now, row["step"])
        first_time, first_step = self._first
        done, left = row["step"] - first_step, row["total_steps"] - row["step"]
        row["wall_seconds"] = now - self._start
        row["eta_seconds"] = (now - first_time) * left / done if done > 0 else None
        self._report(row)


class _TextBar:
    """A one-line progress display on stderr, for when tqdm is not installed."""

    def __call__(self, row: Row) -> None:
        eta = row["eta_seconds"]
        sys.stderr.write(f"\rstep {row['step']} of {row['total_steps']} "
                         f"({100.0 * row['step'] / max(row['total_steps'], 1):.0f} %), "
                         f"{row['wall_seconds']:.0f} s, {'?' if eta is None else f'{eta:.0f}'} s left, "
                         f"{row['contacts']} contacts, {row['fragments']} fragments   ")
        if row["step"] >= row["total_steps"]:
            sys.stderr.write("\n")
        sys.stderr.flush()


class _TqdmBar:
    def __init__(self, tqdm):
        self._tqdm = tqdm
        self._bar = None

    def __call__(self, row: Row) -> None:
        if self._bar is None:
            self._bar = self._tqdm(total=row["total_steps"], initial=row["step"], unit="step", unit_scale=True,
                                   desc="collide")
        self._bar.update(row["step"] - self._bar.n)
        self._bar.set_postfix(contacts=row["contacts"], fragments=row["fragments"], refresh=False)
        if row["step"] >= row["total_steps"]:
            self._bar.close()


def reporter(progress: Progress) -> Optional[Callable[[Row], None]]:
    """The callback the engine calls for collide(progress=...): None; "bar";
    or a function of one row. Anything else is a TypeError naming the argument."""
    if progress is None:
        return None
    if isinstance(progress, str) and progress == "bar":
        try:
            from tqdm import tqdm
            return Timed(_TqdmBar(tqdm))
        except ImportError:
            return Timed(_TextBar())
    if callable(progress):
        return Timed(progress)
    raise TypeError(f"collide(): progress must be None, \"bar\" or a function of one row (a dict), "
                    f"not {type(progress).__name__} {progress!r}")
