#!/usr/bin/env python3
"""scripts/export_study.py: copies finished jobs' small files only, and with
--final-states the final state gzip-compressed, byte-stable across reruns,
with --pictures the final pictures.
Usage: export_study_test.py SOURCE_DIR WORK_DIR"""
import gzip
import json
import os
import shutil
import subprocess
import sys


def main():
    source, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    study = os.path.join(work, "study")
    for job, finished in (("done", True), ("running", False)):
        d = os.path.join(study, "jobs", job)
        os.makedirs(d)
        for name, text in (("timeseries.csv", "step\n0\n"), ("config.toml", "[collision]\n"),
                           ("final.grains", "# dustsim-grains 1\n" + "0 0 1 2 3\n" * 1000),
                           ("checkpoint.bin", "binary"), ("final.png", "picture"),
                           ("final-filling.png", "cut-away"), ("initial.png", "start")):
            with open(os.path.join(d, name), "w") as f:
                f.write(text)
        if finished:
            with open(os.path.join(d, "results.json"), "w") as f:
                json.dump({"outcome": "sticking"}, f)
    with open(os.path.join(study, "manifest.json"), "w") as f:
        json.dump({"jobs": [{"id": "done"}, {"id": "running"}]}, f)
    dest = os.path.join(work, "kept")
    script = os.path.join(source, "scripts", "export_study.py")
    subprocess.run([sys.executable, script, study, dest, "--final-states"], check=True)
    kept = sorted(os.listdir(os.path.join(dest, "jobs")))
    assert kept == ["done"], kept
    files = sorted(os.listdir(os.path.join(dest, "jobs", "done")))
    assert files == ["config.toml", "final.grains.gz", "results.json", "timeseries.csv"], files
    packed = os.path.join(dest, "jobs", "done", "final.grains.gz")
    with gzip.open(packed, "rb") as f, open(os.path.join(study, "jobs", "done", "final.grains"), "rb") as g:
        assert f.read() == g.read()
    first = open(packed, "rb").read()
    subprocess.run([sys.executable, script, study, dest, "--final-states"], check=True)
    assert open(packed, "rb").read() == first, "a rerun changed final.grains.gz's bytes"
    # Without the flag no state is copied.
    plain = os.path.join(work, "plain")
    subprocess.run([sys.executable, script, study, plain], check=True)
    assert not os.path.exists(os.path.join(plain, "jobs", "done", "final.grains.gz"))
    # With --pictures the two final pictures, not the initial one.
    pictures = os.path.join(work, "pictures")
    subprocess.run([sys.executable, script, study, pictures, "--pictures"], check=True)
    files = sorted(os.listdir(os.path.join(pictures, "jobs", "done")))
    assert files == ["config.toml", "final-filling.png", "final.png", "results.json", "timeseries.csv"], files
    with open(os.path.join(pictures, "jobs", "done", "final-filling.png")) as f:
        assert f.read() == "cut-away"
    print("export_study tests passed")


if __name__ == "__main__":
    main()
