#!/usr/bin/env python3
"""Copies a study's small results into a folder that can be committed.

Keeps the study's layout (manifest.json, jobs/<id>/), so that `dustsim
report`, `dustsim table` and scripts/settle_validation.py read the copy as
they read the study; leaves out grain states, checkpoints and pictures.
Only finished jobs (those with a results.json) are copied; running it again
adds the jobs finished since and refreshes the manifest. With --final-states
each job's final.grains goes along gzip-compressed (final.grains.gz, which
dustsim reads as it is), for the few runs whose final state is kept; with
--pictures its final pictures (final.png, by original cluster, and
final-filling.png, the cut-away by local filling factor).

    /usr/bin/python3 scripts/export_study.py runs/STUDY docs/reproduction/STUDY [--final-states] [--pictures]
"""
import argparse
import gzip
import pathlib
import shutil
import sys

STUDY_FILES = ("manifest.json",)
JOB_FILES = ("results.json", "timeseries.csv", "settle.csv", "config.toml")
PICTURES = ("final.png", "final-filling.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", type=pathlib.Path, help="the study's output folder (holding manifest.json and jobs/)")
    ap.add_argument("dest", type=pathlib.Path, help="where the copy goes")
    ap.add_argument("--final-states", action="store_true", help="also each job's final.grains, as final.grains.gz")
    ap.add_argument("--pictures", action="store_true", help="also each job's " + " and ".join(PICTURES))
    args = ap.parse_args()
    if not (args.study / "manifest.json").is_file():
        sys.exit(f"{args.study}: no manifest.json (not a study folder)")
    args.dest.mkdir(parents=True, exist_ok=True)
    for name in STUDY_FILES:
        shutil.copy2(args.study / name, args.dest / name)
    copied = 0
    for results in sorted(args.study.glob("jobs/*/results.json")):
        job = results.parent
        target = args.dest / "jobs" / job.name
        target.mkdir(parents=True, exist_ok=True)
        for name in JOB_FILES + (PICTURES if args.pictures else ()):
            if (job / name).is_file():
                shutil.copy2(job / name, target / name)
        if args.final_states and (job / "final.grains").is_file():
            # mtime=0: the same state gives the same bytes, so git sees no change.
            with open(job / "final.grains", "rb") as src, open(target / "final.grains.gz.tmp", "wb") as raw:
                with gzip.GzipFile(filename="final.grains", mode="wb", compresslevel=9, fileobj=raw, mtime=0) as out:
                    shutil.copyfileobj(src, out)
            (target / "final.grains.gz.tmp").replace(target / "final.grains.gz")
        copied += 1
    size = sum(f.stat().st_size for f in args.dest.rglob("*") if f.is_file())
    print(f"{copied} finished jobs in {args.dest} ({size / 1e6:.2f} MB)")


if __name__ == "__main__":
    main()
