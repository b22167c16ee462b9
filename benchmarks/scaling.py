#!/usr/bin/env python3
"""How the frame grows with triangles, objects, mirrors and reflection depth, for one or two builds.

usage: scaling.py SPECULUM [SPECULUM_B] [--rounds N] [--frames N] [--size WxH]

Runs `speculum bench` on generated scenes (a torus knot of 10k, 100k and 1M triangles over a
floor mirror, the knot scene of ../shared/peers' side-by-side with OpenSceneGraph; 10, 100 and
1000 boxes over the same mirror; the knot over that mirror cut into 1, 4, 16 and 64 mirror tiles,
so that the mirrored pixels stay the same and each tile adds a reflected view; the default scene
at reflection depths 0 to 3), alternating the
builds round by round, and prints Markdown tables of the medians (ms per frame) and, with two
builds, their ratio B/A. Set GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (Mesa frees
large buffers every frame). MSAA is off in the generated scenes, as in the side-by-side.
"""
import argparse
import atexit
import copy
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

# The side-by-side's camera, light and mirror (../shared/peers/knot_mirror.json).
CAMERA = {"position": [0.294135, 25.7352, 27.1401], "target": [0.294135, -1.40488, 0.0],
          "up": [0, 0.707107, -0.707107], "fov_y": 30, "near": 0.9934, "far": 383.8}
MIRROR = {"name": "mirror", "shape": "quad", "size": [14.0487, 14.0487],
          "transform": {"translate": [0.294135, -1.40488, 0.0], "rotate": [-90, 0, 0]},
          "material": {"color": [0.3, 0.3, 0.35]}, "mirror": {"reflectivity": 0.7}}


def scene(objects, mirrors=(MIRROR,)):
    return {"camera": CAMERA, "environment": {"color": [0.2, 0.2, 0.4]},
            "lights": [{"type": "directional", "direction": [0, -0.707107, -0.707107], "intensity": 2.5}],
            "objects": objects + list(mirrors), "render": {"msaa": 1, "max_depth": 1, "shadows": False}}


def knot(work, triangles):
    obj = os.path.join(work, f"knot{triangles}.obj")
    if not os.path.exists(obj):  # 2 · nu · 25 triangles
        subprocess.run([sys.executable, os.path.join(HERE, "gen_torusknot.py"), obj, str(triangles // 50), "25"],
                       check=True)
    return {"name": "knot", "shape": "mesh", "model": os.path.basename(obj),
            "material": {"color": [0.9, 0.45, 0.15], "roughness": 0.4}}


def knot_scene(work, triangles):
    return scene([knot(work, triangles)])


def boxes_scene(count):
    side = 1
    while side * side < count:
        side += 1
    spacing = 12.0 / side
    objects = []
    for i in range(count):
        x, z = i % side, i // side
        objects.append({"name": f"box{i}", "shape": "box", "size": [0.5 * spacing] * 3,
                        "transform": {"translate": [(x - (side - 1) / 2) * spacing + 0.294, 0.0,
                                                    (z - (side - 1) / 2) * spacing]},
                        "material": {"color": [0.9, 0.45, 0.15], "roughness": 0.4}})
    return scene(objects)


def tiles_scene(work, per_side):
    """The 50k-triangle knot over the side-by-side's mirror cut into per_side² tiles, each a mirror."""
    size = MIRROR["size"][0] / per_side
    cx, y, cz = MIRROR["transform"]["translate"]
    tiles = []
    for i in range(per_side * per_side):
        x, z = i % per_side, i // per_side
        tile = copy.deepcopy(MIRROR)
        tile["name"] = f"tile{i}"
        tile["size"] = [size, size]
        tile["transform"]["translate"] = [cx + (x - (per_side - 1) / 2) * size, y, cz + (z - (per_side - 1) / 2) * size]
        tiles.append(tile)
    return scene([knot(work, 50_000)], tiles)


def bench_command(binary, path, size, frames, sets):
    """`speculum bench` of `frames` frames; `path` "" is the built-in default scene."""
    cmd = [binary, "bench"] + ([path] if path else []) + ["--size", size, "--frames", str(frames)]
    for s in sets:
        cmd += ["--set", s]
    return cmd


def bench(binary, path, size, frames, sets):
    """The median frame of one run; `path` "" is the built-in default scene."""
    out = subprocess.run(bench_command(binary, path, size, frames, sets), check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)["frame_ms"]["median"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b", nargs="?")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--size", default="1280x720")
    args = ap.parse_args()
    builds = [args.a] + ([args.b] if args.b else [])
    work = tempfile.mkdtemp(prefix="speculum-scaling-")
    atexit.register(shutil.rmtree, work, ignore_errors=True)  # its meshes and scenes: not left in /tmp

    def write(name, doc):
        path = os.path.join(work, name + ".json")
        with open(path, "w") as f:
            json.dump(doc, f)
        return path

    rows = []  # (table, label, path, sets)
    for t in (10_000, 100_000, 1_000_000):
        path = write(f"knot{t}", knot_scene(work, t))
        for refl in ("false", "true"):
            rows.append(("triangles", f"{t // 1000}k, reflections {refl}", path, [f"render.reflections={refl}"]))
    for n in (10, 100, 1000):
        path = write(f"boxes{n}", boxes_scene(n))
        for refl in ("false", "true"):
            rows.append(("objects", f"{n} boxes, reflections {refl}", path, [f"render.reflections={refl}"]))
    for k in (1, 2, 4, 8):
        path = write(f"tiles{k * k}", tiles_scene(work, k))
        rows.append(("mirrors", f"knot 50k over {k * k} mirror tile{'s' if k > 1 else ''}", path, []))
    for depth in (0, 1, 2, 3):
        sets = ["render.reflections=false"] if depth == 0 else [f"render.max_depth={depth}"]
        rows.append(("depth", f"default scene, max_depth {depth}" + (" (reflections off)" if depth == 0 else ""),
                     "", sets))

    times = {i: [[] for _ in builds] for i in range(len(rows))}
    for r in range(args.rounds):
        for i, (_, label, path, sets) in enumerate(rows):
            for b, binary in enumerate(builds):
                times[i][b].append(bench(binary, path, args.size, args.frames, sets))
            print(f"round {r + 1}: {label}: " + ", ".join(f"{t[-1]:.1f}" for t in times[i]), file=sys.stderr)

    current = None
    for i, (table, label, _, _) in enumerate(rows):
        if table != current:
            current = table
            head = "| " + table + " | " + " | ".join(f"build {chr(65 + b)} ms" for b in range(len(builds)))
            head += " | B/A |" if len(builds) == 2 else " |"
            print("\n" + head)
            print("|" + "---|" * (len(builds) + 1 + (1 if len(builds) == 2 else 0)))
        med = [statistics.median(t) for t in times[i]]
        line = f"| {label} | " + " | ".join(f"{m:.1f}" for m in med)
        if len(builds) == 2:
            ratio = statistics.median(b / a for a, b in zip(times[i][0], times[i][1]))
            line += f" | {ratio:.2f}"
        print(line + " |")


if __name__ == "__main__":
    main()
