#!/usr/bin/env python3
"""The performance goals' own pairs, each alternated round by round, as ratios measured in one run.

usage: goals.py SPECULUM [--rounds N] [--frames N] [--only NAME ...] [--instructions]

Each goal of the performance work that is a ratio of two of Speculum's own frames (the mirror's
overhead on the side-by-side's knot and on the 64 spheres, the default scene's, the probes'):
both frames of a pair are timed with `speculum bench` one after the other in every round, so that
a busy moment on a shared machine falls on both, and the ratio is the median of the per-round
ratios, with their range. The comparisons with the peers are their own scripts'
(../shared/peers/side_by_side.sh and threejs/run.sh). Prints a Markdown table. Set
GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (Mesa frees large buffers every frame).

With --instructions, each frame is counted instead of timed: valgrind's callgrind runs
`speculum bench --warmup 1` for one frame and for three, with llvmpipe's rasterisation on the
application's thread (LP_NUM_THREADS=0) and Mesa's shader cache off (so that both runs compile
alike), and the frame is the difference halved. The counts repeat to the instruction, so each
ratio needs one run, not rounds, and holds on a noisy machine. They weigh all the CPU work a
frame costs, not its time on several cores: llvmpipe shades vertices on one thread and
rasterises on the others, so a frame whose extra work is vertices takes longer than its count
says, and one whose extra work is pixels shorter.
"""
import argparse
import atexit
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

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


def instructions(binary, path, size, sets, work):
    """Instructions of one frame (callgrind), after a warm-up frame; `path` "" is the default scene."""
    env = dict(os.environ, LP_NUM_THREADS="0", MESA_SHADER_CACHE_DISABLE="true")
    counts = []
    for frames in (1, 3):
        fd, out = tempfile.mkstemp(suffix=".callgrind", dir=work)
        os.close(fd)
        # valgrind's own lines go to a log, so that a failure shows Speculum's message alone.
        cmd = ["valgrind", "--tool=callgrind", "--log-file=" + out + ".log", "--callgrind-out-file=" + out]
        cmd += scaling.bench_command(binary, path, size, frames, sets) + ["--warmup", "1"]
        run = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            sys.exit(f"goals.py: {' '.join(cmd)} failed:\n{run.stderr[-2000:]}")
        with open(out) as f:
            counts.append(next(int(line.split()[1]) for line in f if line.startswith("summary:")))
        os.remove(out)
        os.remove(out + ".log")
    return (counts[1] - counts[0]) / 2


def count_pairs(args, pairs, path, work):
    """Each frame of the pairs counted once (a frame shared by two pairs too), one a core at a time."""
    frames = sorted({(s, size, tuple(sets)) for _, _, measured, base in pairs for s, size, sets in (measured, base)})
    with ThreadPoolExecutor(max_workers=max(1, min(len(frames), os.cpu_count() or 1))) as pool:
        counted = dict(zip(frames, pool.map(lambda f: instructions(args.speculum, path(f[0]), f[1], list(f[2]), work),
                                            frames)))
    print("| goal | target | ratio | instructions a frame (M) | |")
    print("|---|---|---|---|---|")
    for name, target, measured, base in pairs:
        m, b = (counted[(s, size, tuple(sets))] for s, size, sets in (measured, base))
        print(f"| {name} | ≤ {target} | {m / b:.3f} | {m / 1e6:,.1f} / {b / 1e6:,.1f} | "
              f"{'met' if m / b <= target else 'not met'} |", flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("speculum")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--only", nargs="*", default=[], help="pairs whose name contains one of these")
    ap.add_argument("--instructions", action="store_true",
                    help="count each frame's instructions with callgrind instead of timing it")
    args = ap.parse_args()
    if args.instructions and shutil.which("valgrind") is None:
        sys.exit("goals.py: --instructions needs valgrind (Debian's valgrind package)")
    work = tempfile.mkdtemp(prefix="speculum-goals-")
    atexit.register(shutil.rmtree, work, ignore_errors=True)  # its meshes and scenes: not left in /tmp
    knot = os.path.join(work, "knot.json")
    with open(knot, "w") as f:
        json.dump(scaling.knot_scene(work, 50_000), f)

    def path(scene):
        return knot if scene == "knot" else os.path.join(SCENES, scene) if scene else ""

    pairs = [p for p in PAIRS if not args.only or any(o in p[0] for o in args.only)]
    if args.instructions:
        count_pairs(args, pairs, path, work)
        return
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
