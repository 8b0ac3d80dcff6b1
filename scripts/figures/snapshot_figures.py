#!/usr/bin/env python3
"""Figures of the reference study made of dustsim's own pictures (Ringl et al. 2012).

Usage:
  snapshot_figures.py over-time RUN_DIR --out PNG [--title T]
      every snapshot-*.png of one collision, in time order, with initial.png
      first (Fig. 1: a collision every 5 us)
  snapshot_figures.py finals STUDY_DIR --out PNG [--where KEY=VALUE ...] [--cut-away] [--title T]
      the final state of each finished job of a study (manifest order), one
      column per job, final.png on top and with --cut-away final-filling.png
      below (Figs. 2, 3, 7, 9); --where keeps the jobs whose point has that value

The pictures are the ones `dustsim collide` renders (output.pictures = true),
framed on the largest fragments unless output.picture_frame = "all".
Exit status 2 for a missing folder or no pictures to tile, 0 otherwise.
"""

import argparse
import glob
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
except ImportError as missing:
    sys.exit(f"snapshot_figures: {missing} in {sys.executable}; install python3-matplotlib and run with /usr/bin/python3")

import study_tables as st


class Nothing(Exception):
    """No picture to tile; the message says why."""


def tile(images, titles, columns, out, title, tile_inches=3.2):
    """Images in a grid of `columns`, each with its caption, saved atomically to `out`."""
    rows = (len(images) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(tile_inches * columns, tile_inches * rows + 0.6),
                             squeeze=False, layout="constrained")
    for k, ax in enumerate(axes.flat):
        ax.axis("off")
        if k < len(images):
            ax.imshow(mpimg.imread(images[k]))
            ax.set_title(titles[k], fontsize="small")
    if title:
        fig.suptitle(title)
    save_palette_png(fig, out, dpi=150)
    plt.close(fig)


def save_palette_png(fig, out, dpi, colors=128):
    """`fig` as a PNG of `colors` palette colours, saved atomically to `out`.
    The tiles are shaded spheres in a few hues (by cluster) or in the
    renderer's stepped filling-factor scale: the palette image looks the
    same and takes a quarter to a third of the RGB one's bytes (Fig. 1's 21
    tiles of 2 x 7200 grains: 0.77 MB against 2.7 MB). Median cut without
    dithering, so the same figure gives the same bytes."""
    import io

    from PIL import Image  # python3-pil, a dependency of python3-matplotlib

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight")
    buffer.seek(0)
    image = Image.open(buffer).convert("RGB")
    palette = image.quantize(colors=colors, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    st.replace_atomically(out, lambda tmp: palette.save(tmp, format="PNG", optimize=True))


def results_of(run_dir):
    """A run's results.json as a dict ({} if it has none yet)."""
    try:
        with open(os.path.join(run_dir, "results.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def run_title(run_dir):
    """'v = 5 m/s, b = 0.8 R, N = 7200' and the outcome, from a run's results.json."""
    r = results_of(run_dir)
    if not r:
        return os.path.basename(os.path.normpath(run_dir))
    c = r.get("config", {}).get("collision", {})
    return (f"v = {c.get('speed', 0):g} m/s, b = {c.get('impact_parameter', 0):g} R, N = {c.get('grains', 0)}"
            f"\n{r.get('outcome', '?')}, N1 = {r.get('n1', '?')}, φ = {r.get('filling_factor', 0):.3f}")


def over_time(args):
    if not os.path.isdir(args.dir):
        raise FileNotFoundError(args.dir)
    snaps = sorted(glob.glob(os.path.join(args.dir, "snapshot-*.png")))
    initial = os.path.join(args.dir, "initial.png")
    images = ([initial] if os.path.isfile(initial) else []) + snaps
    if not images:
        raise Nothing(f"{args.dir} has no initial.png or snapshot-*.png (run with output.pictures = true)")
    dt = results_of(args.dir).get("config", {}).get("model", {}).get("time_step")
    titles = []
    for path in images:
        name = os.path.basename(path)
        if name == "initial.png":
            titles.append("t = 0")
        else:
            step = int(name.removeprefix("snapshot-").removesuffix(".png"))
            titles.append(f"t = {step * dt * 1e6:.3g} µs" if dt else f"step {step}")
    tile(images, titles, min(5, len(images)), args.out, args.title or run_title(args.dir).replace("\n", ": "))
    return images


def matches(point, where):
    for key, value in where:
        if key not in point:
            return False
        have = point[key]
        try:
            if float(have) != float(value):
                return False
        except (TypeError, ValueError):
            if str(have) != value:
                return False
    return True


def finals(args):
    manifest = os.path.join(args.dir, "manifest.json")
    if not os.path.isfile(manifest):
        raise FileNotFoundError(manifest)
    with open(manifest) as f:
        jobs = json.load(f)["jobs"]
    where = []
    for item in args.where or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--where {item}: expected KEY=VALUE")
        where.append((key, value))
    runs = [os.path.join(args.dir, "jobs", j["id"]) for j in jobs if matches(j.get("point", {}), where)]
    runs = [r for r in runs if os.path.isfile(os.path.join(r, "final.png"))]
    if not runs:
        raise Nothing(f"no finished job with final.png in {args.dir}" + (f" where {args.where}" if where else ""))
    images = [os.path.join(r, "final.png") for r in runs]
    titles = [run_title(r) for r in runs]
    if args.cut_away:
        images += [os.path.join(r, "final-filling.png") for r in runs]
        titles += ["cut-away, local filling factor"] * len(runs)
    tile(images, titles, len(runs), args.out, args.title)
    return images


def main(argv=None):
    parser = argparse.ArgumentParser(description="Reference-study figures tiled from dustsim's pictures.")
    sub = parser.add_subparsers(dest="kind", required=True)
    t = sub.add_parser("over-time", help="one run's snapshots in time order (Fig. 1)")
    t.add_argument("dir", help="a run folder of dustsim collide")
    f = sub.add_parser("finals", help="the final states of a study's jobs (Figs. 2, 3, 7, 9)")
    f.add_argument("dir", help="a study folder of dustsim sweep")
    f.add_argument("--where", nargs="+", metavar="KEY=VALUE", help="only jobs whose point has these values")
    f.add_argument("--cut-away", action="store_true", help="add the cut-aways by local filling factor below")
    for p in (t, f):
        p.add_argument("--out", required=True, help="the PNG to write")
        p.add_argument("--title", default=None)
    args = parser.parse_args(argv)
    try:
        images = over_time(args) if args.kind == "over-time" else finals(args)
    except (FileNotFoundError, Nothing) as why:
        print(f"snapshot_figures: {why}", file=sys.stderr)
        return 2
    print(f"snapshot_figures: wrote {args.out} ({len(images)} pictures)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
