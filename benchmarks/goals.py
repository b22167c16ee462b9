#!/usr/bin/env python3
"""The performance goals' own pairs, each alternated round by round, as ratios measured in one run.

usage: goals.py SPECULUM [--rounds N] [--frames N] [--only NAME ...]

Each goal of the performance work that is a ratio of two of Speculum's own frames (the mirror's
overhead on the side-by-side's knot and on the 64 spheres, the default scene's, the probes'):
both frames of a pair are timed with `speculum bench` one after the other in every round, so that
a busy moment on a shared machine falls on both, and the ratio is the median of the per-round
ratios, with their range. The comparisons with the peers are their own scripts'
(../shared/peers/side_by_side.sh and threejs/run.sh). Prints a Markdown table. Set
GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (Mesa frees large buffers every frame).
"""
import argparse
import atexit
import json
import os
import shutil
import statistics
import sys
import tempfile

import scaling

REPO = os.path.dirname(scaling.HERE)
SCENES = os.path.join(REPO, "scenes")
PLAIN = ["render.reflections=false"]
NO_PROBES = ["render.probes=false"]

# (name, target, (scene, size, sets) of the frame measured, (scene, size, sets) of the frame it is
# divided by); scene "knot" is the side-by-side's, "" the built-in default scene.
PAIRS = [
    ("knot, mirror / plain, 1280x720", 1.4, ("knot", "1280x720", []), ("knot", "1280x720", PLAIN)),
    ("knot, mirror / plain, 640x360", 1.4, ("knot", "640x360", []), ("knot", "640x360", PLAIN)),
    ("knot with render.reflection_lod=0.25, mirror / plain, 1280x720", 1.4,
     ("knot", "1280x720", ["render.reflection_lod=0.25"]), ("knot", "1280x720", PLAIN)),
    ("64 spheres, mirror / plain (4x MSAA)", 1.5,
     ("sphere_grid.json", "1280x720", []), ("sphere_grid.json", "1280x720", PLAIN)),
    ("default scene, mirror / plain (4x MSAA)", 1.5, ("", "1280x720", []), ("", "1280x720", PLAIN)),
    ("probe_bench, 128² every frame / no probes", 1.2,
     ("probe_bench.json", "1280x720", []), ("probe_bench.json", "1280x720", NO_PROBES)),
    ("probe_bench, 256² every frame / no probes", 1.35,
     ("probe_bench.json", "1280x720", ["objects.chrome_ball.probe.resolution=256"]),
     ("probe_bench.json", "1280x720", NO_PROBES)),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("speculum")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--only", nargs="*", default=[], help="pairs whose name contains one of these")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="speculum-goals-")
    atexit.register(shutil.rmtree, work, ignore_errors=True)  # its meshes and scenes: not left in /tmp
    knot = os.path.join(work, "knot.json")
    with open(knot, "w") as f:
        json.dump(scaling.knot_scene(work, 50_000), f)

    def path(scene):
        return knot if scene == "knot" else os.path.join(SCENES, scene) if scene else ""

    pairs = [p for p in PAIRS if not args.only or any(o in p[0] for o in args.only)]
    print("| goal | target | ratio (range) | ms | |")
    print("|---|---|---|---|---|")
    for name, target, measured, base in pairs:
        rows = []
        for r in range(args.rounds):
            rows.append([scaling.bench(args.speculum, path(s), size, args.frames, sets) for s, size, sets in (measured, base)])
            print(f"round {r + 1}: {name}: {rows[-1][0]:.1f} / {rows[-1][1]:.1f} ms", file=sys.stderr)
        ratios = [m / b for m, b in rows]
        ratio = statistics.median(ratios)
        ms = f"{statistics.median(m for m, _ in rows):.1f} / {statistics.median(b for _, b in rows):.1f}"
        print(f"| {name} | ≤ {target} | {ratio:.2f} ({min(ratios):.2f}–{max(ratios):.2f}) | {ms} | "
              f"{'met' if ratio <= target else 'not met'} |", flush=True)


if __name__ == "__main__":
    main()
