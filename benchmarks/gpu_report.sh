#!/usr/bin/env bash
# The performance work's benchmarks on a real GPU, timed by timer queries, as one short run on a
# machine that has a GPU and its driver but nothing else of this project's (no packages, no
# network). Three steps:
#
#   benchmarks/gpu_report.sh pack [BUILD_DIR]   here: build/gpu-bundle.tar.gz from a build
#                                               (default build/release): the CLI, every library
#                                               it loads but the GL ones, glibc's loader, the knot
#   benchmarks/gpu_report.sh run OUT [ROUNDS]   there, from the repository root, with the bundle
#                                               beside it: `speculum bench` JSON for each case,
#                                               ROUNDS (default 3) alternated rounds, into OUT
#   benchmarks/gpu_report.sh summary OUT        here: Markdown tables of OUT's medians and ratios
#
# The cases: the default scene at 1920x1080 with and without reflections, the side-by-side's
# knot over its floor mirror at 1280x720 and 1920x1080, the 64 spheres, and probe_bench at 128²,
# 256² and without probes. On a GPU `speculum bench` times passes with timer queries (its
# "timer" says which); frame_ms is always whole finished frames. To try `run` without a GPU:
# GPU_REPORT_SOFTWARE=1 (llvmpipe allowed) and GPU_REPORT_FRAMES=N (default 300).
set -euo pipefail
export ROOT; ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUNDLE_ARCHIVE=$ROOT/build/gpu-bundle.tar.gz

# The GL libraries come from the machine's driver, never from here: Mesa's would run llvmpipe.
is_gl_library() { [[ $(basename "$1") =~ ^lib(GL|EGL|GLX|GLdispatch|OpenGL|GLES|gbm|drm|glapi|nvidia) ]]; }

pack() {
    local build=${1:-$ROOT/build/release}
    [ -x "$build/speculum" ] || { echo "gpu_report: no $build/speculum; build it first" >&2; exit 1; }
    local work; work=$(mktemp -d); trap 'rm -rf "$work"' RETURN
    local b=$work/gpu-bundle; mkdir -p "$b/lib" "$b/glvnd"
    cp "$build/speculum" "$b/speculum"
    local loader=""
    while read -r name _ path _; do
        case $name in */ld-linux*) loader=$name; continue ;; esac
        [[ -n ${path:-} && -f $path ]] || continue
        is_gl_library "$path" || cp -L "$path" "$b/lib/"
    done < <(ldd "$build/speculum")
    cp -L "$loader" "$b/ld.so"
    strip --strip-unneeded "$b/speculum" "$b"/lib/*.so* 2>/dev/null || true
    # glvnd's dispatch libraries (vendor-neutral), used there only if the machine has none.
    for l in libEGL.so.1 libGLdispatch.so.0 libOpenGL.so.0 libGL.so.1 libGLX.so.0; do
        local p; p=$(ldconfig -p | awk -v l="$l" '$1 == l && /x86-64/ {print $NF; exit}')
        [ -n "$p" ] && cp -L "$p" "$b/glvnd/"
    done
    # The side-by-side's knot scene (scaling.py's, which mirrors ../shared/peers' knot_mirror.json).
    python3 - "$b" <<'PY'
import json, os, sys
sys.path.insert(0, os.path.join(os.environ.get("ROOT", "."), "benchmarks"))
import scaling
json.dump(scaling.knot_scene(sys.argv[1], 50_000), open(os.path.join(sys.argv[1], "knot.json"), "w"))
PY
    tar -C "$work" -czf "$BUNDLE_ARCHIVE" gpu-bundle
    echo "gpu_report: wrote $BUNDLE_ARCHIVE ($(du -h "$BUNDLE_ARCHIVE" | cut -f1)); on the GPU machine, carry build/gpu-bundle.tar.gz and run"
    echo "  benchmarks/gpu_report.sh run \"\$OUT\""
}

# The first of `names` found in the machine's library directories, else nothing.
system_library() {
    local d
    for d in /usr/lib/x86_64-linux-gnu /lib/x86_64-linux-gnu /usr/lib64 /lib64 /usr/lib /usr/local/nvidia/lib64; do
        for n in "$@"; do [ -e "$d/$n" ] && { echo "$d/$n"; return; }; done
    done
    return 0
}

run() {
    local out=${1:?usage: gpu_report.sh run OUT [ROUNDS]} rounds=${2:-3}
    mkdir -p "$out"; out=$(cd "$out" && pwd)
    local work; work=$(mktemp -d); trap 'rm -rf "$work"' RETURN
    tar -C "$work" -xzf "$BUNDLE_ARCHIVE"
    local b=$work/gpu-bundle libs=$work/gpu-bundle/lib
    {
        echo "# machine"; uname -a; nvidia-smi 2>&1 | head -15 || true
        # glvnd's libEGL from the machine where it has one; the bundle's otherwise.
        local egl; egl=$(system_library libEGL.so.1)
        [ -n "$egl" ] || libs=$libs:$b/glvnd
        echo "libEGL.so.1: ${egl:-none here, so the bundled glvnd}"
        # The NVIDIA driver's EGL vendor: its glvnd file if the machine has one, else one written here.
        local vendor; vendor=$(grep -ls nvidia /usr/share/glvnd/egl_vendor.d/*.json /etc/glvnd/egl_vendor.d/*.json 2>/dev/null | head -1 || true)
        local nv; nv=$(system_library libEGL_nvidia.so.0)
        if [ -z "$vendor" ] && [ -n "$nv" ]; then
            vendor=$work/10_nvidia.json
            printf '{"file_format_version": "1.0.0", "ICD": {"library_path": "%s"}}\n' "$nv" > "$vendor"
        fi
        [ -n "$vendor" ] && export __EGL_VENDOR_LIBRARY_FILENAMES=$vendor
        echo "EGL vendor: ${vendor:-none found}; libEGL_nvidia: ${nv:-none found}"
    } > "$out/machine.txt" 2>&1
    spec() { "$b/ld.so" --library-path "$libs" "$b/speculum" "$@"; }
    # Stop at once if the context is not on the GPU: a software frame here would waste the loan.
    spec bench --frames 1 --warmup 0 > "$out/probe.json" 2>> "$out/machine.txt" || { cat "$out/machine.txt"; exit 1; }
    if grep -q llvmpipe "$out/probe.json" && [ -z "${GPU_REPORT_SOFTWARE:-}" ]; then echo "gpu_report: the context runs llvmpipe, not the GPU" >&2; cat "$out/machine.txt" "$out/probe.json" >&2; exit 1; fi
    local knot=$b/knot.json scenes=$ROOT/scenes
    local -a cases=(
        "default_1080_mirror|--size 1920x1080"
        "default_1080_plain|--size 1920x1080 --set render.reflections=false"
        "knot_720_mirror|$knot --size 1280x720"
        "knot_720_plain|$knot --size 1280x720 --set render.reflections=false"
        "knot_1080_mirror|$knot --size 1920x1080"
        "knot_1080_plain|$knot --size 1920x1080 --set render.reflections=false"
        "spheres_mirror|$scenes/sphere_grid.json"
        "spheres_plain|$scenes/sphere_grid.json --set render.reflections=false"
        "probe_128|$scenes/probe_bench.json"
        "probe_256|$scenes/probe_bench.json --set objects.chrome_ball.probe.resolution=256"
        "probe_none|$scenes/probe_bench.json --set render.probes=false"
    )
    local r c
    for r in $(seq "$rounds"); do
        for c in "${cases[@]}"; do
            # shellcheck disable=SC2086  # the case's arguments split on spaces
            spec bench ${c#*|} --frames "${GPU_REPORT_FRAMES:-300}" --warmup 30 > "$out/${c%%|*}.r$r.json" 2>> "$out/machine.txt"
        done
    done
    echo "gpu_report: $(find "$out" -name '*.r*.json' | wc -l) runs in $out; summarise here with: benchmarks/gpu_report.sh summary $out"
}

summary() {
    python3 - "${1:?usage: gpu_report.sh summary OUT}" <<'PY'
import glob, json, os, re, statistics as st, sys
out = sys.argv[1]
runs = {}
for path in sorted(glob.glob(os.path.join(out, "*.r*.json"))):
    name, rnd = re.match(r"(.+)\.r(\d+)\.json$", os.path.basename(path)).groups()
    runs.setdefault(name, {})[int(rnd)] = json.load(open(path))
any_run = next(iter(next(iter(runs.values())).values()))
print(f"{any_run['renderer']}, timer: {any_run['timer']}, {len(next(iter(runs.values())))} rounds\n")
print("| case | size | frame ms (median) | passes (ms, medians) |\n|---|---|---|---|")
for name, by_round in runs.items():
    frames = [r["frame_ms"]["median"] for r in by_round.values()]
    passes = {}
    for r in by_round.values():
        for k, v in r["passes"].items(): passes.setdefault(k, []).append(v)
    r0 = next(iter(by_round.values()))
    text = ", ".join(f"{k} {st.median(v):.3f}" for k, v in passes.items())
    print(f"| {name} | {r0['width']}x{r0['height']} | {st.median(frames):.3f} | {text} |")
pairs = [("default 1920x1080, mirror / plain", "default_1080_mirror", "default_1080_plain"),
         ("knot 1280x720, mirror / plain", "knot_720_mirror", "knot_720_plain"),
         ("knot 1920x1080, mirror / plain", "knot_1080_mirror", "knot_1080_plain"),
         ("64 spheres, mirror / plain", "spheres_mirror", "spheres_plain"),
         ("probe_bench 128² / no probe", "probe_128", "probe_none"),
         ("probe_bench 256² / no probe", "probe_256", "probe_none")]
print("\n| ratio (per round, median and range) | |\n|---|---|")
for label, a, b in pairs:
    if a not in runs or b not in runs: continue
    q = [runs[a][i]["frame_ms"]["median"] / runs[b][i]["frame_ms"]["median"] for i in runs[a] if i in runs[b]]
    print(f"| {label} | {st.median(q):.2f} ({min(q):.2f}–{max(q):.2f}) |")
PY
}

case ${1:-} in
    pack) shift; pack "$@" ;;
    run) shift; run "$@" ;;
    summary) shift; summary "$@" ;;
    *) sed -n '2,19p' "$0" >&2; exit 2 ;;
esac
