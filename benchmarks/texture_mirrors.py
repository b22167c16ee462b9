#!/usr/bin/env python3
"""Texture mirrors against stencil mirrors, timed with `speculum bench` side by side.

  benchmarks/texture_mirrors.py [--build DIR] [--rounds N] [--frames N] [--size WxH]

Every variant runs once per round, in turn, so that the machine's drift falls on all of them
alike; the table gives each variant's median frame time over the rounds, its ratio to the
stencil variant of its group, and the passes that the texture method adds. Run with
GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824 (Mesa frees large buffers every frame).
Groups: the default scene's floor mirror by method, resolution scale and roughness; facing
mirrors by depth; 1, 2 and 4 wall mirrors.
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

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def wall_mirrors(count):
    """`count` wall mirrors side by side behind a sphere, each seen whole by the camera."""
    objects = [{"name": "floor", "shape": "quad", "size": [12, 8], "transform": {"rotate": [-90, 0, 0]},
                "material": {"color": [0.5, 0.5, 0.5], "roughness": 0.8}},
               {"name": "ball", "shape": "sphere", "radius": 0.5, "transform": {"translate": [0, 0.5, 1.5]},
                "material": {"color": [0.8, 0.1, 0.1], "roughness": 0.3}}]
    width = 8.0 / count
    for i in range(count):
        x = -4.0 + width * (i + 0.5)
        objects.append({"name": f"mirror{i}", "shape": "quad", "size": [width * 0.9, 2.4],
                        "transform": {"translate": [x, 1.3, -1], "rotate": [0, 0, 0]},
                        "material": {"color": [0.05, 0.05, 0.05], "roughness": 0.2},
                        "mirror": {"reflectivity": 0.9}})
    return {"camera": {"position": [0, 1.6, 6], "target": [0, 1.0, 0], "fov_y": 60},
            "environment": {"color": [0.2, 0.22, 0.25]},
            "lights": [{"type": "point", "position": [2, 4, 3], "intensity": 20}],
            "render": {"max_depth": 1}, "objects": objects}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build/release")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--size", default="1280x720")
    args = parser.parse_args()
    speculum = os.path.join(args.build, "speculum")
    if not os.access(speculum, os.X_OK):
        sys.exit(f"texture_mirrors.py: no {speculum}; build it first (--build DIR)")

    tmp = tempfile.mkdtemp(prefix="speculum-texture-bench-")
    atexit.register(shutil.rmtree, tmp, ignore_errors=True)  # its meshes and scenes: not left in /tmp
    scenes = {}
    for n in (1, 2, 4):
        path = os.path.join(tmp, f"walls{n}.json")
        with open(path, "w") as f:
            json.dump(wall_mirrors(n), f)
        scenes[n] = path
    facing = os.path.join(ROOT, "scenes", "facing_mirrors.json")

    floor = "objects.floor_mirror.mirror."
    tex = [f"{floor}method=\"texture\"", f"{floor}roughness=0"]
    variants = [  # (group, name, scene or None, overrides); the group's first is its baseline
        ("floor", "stencil", None, []),
        ("floor", "texture, scale 1", None, tex),
        ("floor", "texture, scale 0.5", None, tex + [f"{floor}resolution_scale=0.5"]),
        ("floor", "texture, scale 0.25", None, tex + [f"{floor}resolution_scale=0.25"]),
        ("floor", "texture, roughness 0.3", None, [f"{floor}method=\"texture\"", f"{floor}roughness=0.3"]),
        ("floor", "texture, roughness 0.3, scale 0.5", None,
         [f"{floor}method=\"texture\"", f"{floor}roughness=0.3", f"{floor}resolution_scale=0.5"]),
    ]
    both = [f"objects.{m}_mirror.mirror.{k}" for m in ("left", "right") for k in ("method=\"texture\"", "roughness=0")]
    for depth in (1, 2, 3, 4):
        d = [f"render.max_depth={depth}"]
        variants.append((f"depth {depth}", "stencil", facing, d))
        variants.append((f"depth {depth}", "texture", facing, d + both))
    for n in (1, 2, 4):
        t = [o for i in range(n) for o in (f"objects.mirror{i}.mirror.method=\"texture\"", f"objects.mirror{i}.mirror.roughness=0")]
        variants.append((f"{n} mirrors", "stencil", scenes[n], []))
        variants.append((f"{n} mirrors", "texture", scenes[n], t))

    results = {i: [] for i in range(len(variants))}
    for r in range(args.rounds):
        for i, (group, name, scene, overrides) in enumerate(variants):
            cmd = [speculum, "bench", "--frames", str(args.frames), "--size", args.size]
            if scene:
                cmd.append(scene)
            for o in overrides:
                cmd += ["--set", o]
            out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
            results[i].append(json.loads(out))
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr)

    print(f"| group | variant | frame ms (median of {args.rounds}) | ratio | reflected_scene | reflection_resolve "
          f"| reflection_blur | mirror_surface |")
    print("|---|---|--:|--:|--:|--:|--:|--:|")
    baseline = {}
    for i, (group, name, _, _) in enumerate(variants):
        runs = results[i]
        frame = statistics.median(run["frame_ms"]["median"] for run in runs)
        baseline.setdefault(group, frame)
        def passes(key):
            return statistics.median(run["passes"].get(key, 0.0) for run in runs)
        print(f"| {group} | {name} | {frame:.1f} | {frame / baseline[group]:.2f} | {passes('reflected_scene'):.1f} "
              f"| {passes('reflection_resolve'):.2f} | {passes('reflection_blur'):.2f} | {passes('mirror_surface'):.2f} |")


if __name__ == "__main__":
    main()
