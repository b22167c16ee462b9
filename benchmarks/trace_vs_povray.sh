#!/usr/bin/env bash
# Times `speculum trace` against POV-Ray 3.7 on the same work: the same scene (exported by
# speculum_povray_export), 1280x720, 16 samples a pixel, the same reflection depth, 1 and 2
# threads. Builds nothing. See benchmarks/README.md, "Timing against POV-Ray".
#
#   benchmarks/trace_vs_povray.sh [--build DIR] [--runs N] [--threads "1 2"] [--size WxH]
#                                 [--keep DIR] [SCENE.json]
#
# DIR (default build/ci) must hold `speculum` and `benchmarks/speculum_povray_export`; time a
# Release build. Without SCENE.json, the built-in default scene.
set -euo pipefail

build=build/ci
runs=3
threads_list="1 2"
keep=""
scene=""
width=1280
height=720
spp=16

usage() { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
    case "$1" in
        --build) build="$2"; shift 2 ;;
        --runs) runs="$2"; shift 2 ;;
        --threads) threads_list="$2"; shift 2 ;;
        --keep) keep="$2"; shift 2 ;;
        --size) width="${2%%x*}"; height="${2##*x}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        -*) echo "trace_vs_povray.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
        *) [ -z "$scene" ] || { echo "trace_vs_povray.sh: one scene at most" >&2; exit 2; }
           scene="$1"; shift ;;
    esac
done

speculum="$(realpath "$build/speculum" 2>/dev/null || true)"
exporter="$(realpath "$build/benchmarks/speculum_povray_export" 2>/dev/null || true)"
for f in "$speculum" "$exporter"; do
    [ -n "$f" ] && [ -x "$f" ] || {
        echo "trace_vs_povray.sh: $build needs speculum and benchmarks/speculum_povray_export" \
             "(ninja -C $build speculum_cli speculum_povray_export)" >&2
        exit 2
    }
done
"$speculum" --help 2>/dev/null | grep -q '^ *trace ' || {
    echo "trace_vs_povray.sh: $speculum has no trace command (build it from a tree with speculum trace)" >&2; exit 2; }
command -v povray >/dev/null || { echo "trace_vs_povray.sh: povray not found (apt-get install povray)" >&2; exit 2; }
[ -z "$scene" ] || scene="$(realpath "$scene")"

# POV-Ray's Debian povray.conf restricts file I/O to ., /tmp and $HOME (read+write): work in a
# directory under /tmp and run povray from inside it with relative file names.
if [ -n "$keep" ]; then
    mkdir -p "$keep"; work="$(realpath "$keep")"
else
    work="$(mktemp -d /tmp/trace_vs_povray.XXXXXX)"
    trap 'rm -rf "$work"' EXIT
fi
# The same allocator setting on both sides: no trimming of the heap between allocations.
export GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824
# POV-Ray reads ~/.povray/3.7/povray.conf after /etc/povray/3.7/povray.conf and warns when it is
# missing: run it with HOME set to a directory holding an empty one.
mkdir -p "$work/home/.povray/3.7"
: > "$work/home/.povray/3.7/povray.conf"

"$exporter" ${scene:+"$scene"} -o "$work/scene.pov" --size "${width}x${height}"

# timed LOG COMMAND...: runs it with its output in LOG; sets wall and cpu (user + system
# seconds, its children included). CPU time is the steadier figure on a shared machine.
timed() {
    local log="$1" TIMEFORMAT='%R %U %S' user sys
    shift
    { time "$@" > "$log" 2>&1; } 2> "$work/time.txt" || return 1
    read -r wall user sys < "$work/time.txt"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    wall=$(awk -v w="$wall" 'BEGIN { printf "%.2f", w }')
}
ratio() { awk -v p="$1" -v s="$2" 'BEGIN { printf "%.2f", (s > 0 ? p / s : 0) }'; }
povray_in_work() ( cd "$work" && HOME="$work/home" exec povray "$@" )
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else printf "%.2f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# POV-Ray: anti-aliasing method 1 (non-adaptive), threshold 0 (every pixel supersampled), depth 4
# (4x4 sub-samples): each pixel is one centre ray plus 16 sub-pixel rays, averaged over 17.
# +A0.0 +AM1 +R4; -D no display window; +WT the render threads; no jitter (-J).
pov_flags="+W$width +H$height +A0.0 +AM1 +R4 -J -D +FN"

echo "scene: ${scene:-built-in default}; ${width}x${height}; speculum --spp $spp; povray $pov_flags"
echo "speculum: $speculum"
echo "povray:   $(povray --version 2>&1 | grep -m1 'POV-Ray')"
echo "machine:  $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "date:     $(date -u '+%Y-%m-%d %H:%M UTC')"
loadavg() { cut -d' ' -f1-3 /proc/loadavg; }
echo "load:     $(loadavg) (1, 5, 15 min: other work on the machine slows both sides)"
echo

summary=""
for t in $threads_list; do
    pov_times=(); spec_times=(); pov_cpus=(); spec_cpus=(); rays_line=""
    for r in $(seq 1 "$runs"); do
        # Alternate the two, so that a busy moment on the machine falls on both.
        timed "$work/pov.log" povray_in_work +Iscene.pov +Opov.png $pov_flags +WT"$t" || {
            echo "povray failed:" >&2; tail -20 "$work/pov.log" >&2; exit 1; }
        pov_times+=("$wall"); pov_cpus+=("$cpu")

        timed "$work/speculum.log" "$speculum" trace ${scene:+"$scene"} -o "$work/speculum.png" \
            --size "${width}x${height}" --spp "$spp" --threads "$t" || {
            echo "speculum trace failed:" >&2; tail -20 "$work/speculum.log" >&2; exit 1; }
        spec_times+=("$wall"); spec_cpus+=("$cpu")
        # Its own summary: "speculum: wrote FILE (WxH, N spp, R M rays in S s, X M rays/s, T threads)".
        rays_line="$(grep -m1 'rays/s' "$work/speculum.log" | sed 's/^.*(\(.*\))$/\1/' || true)"
        echo "threads $t run $r: povray ${pov_times[-1]} s (cpu ${pov_cpus[-1]} s), speculum ${spec_times[-1]} s (cpu ${spec_cpus[-1]} s)"
        echo "    speculum: ${rays_line:-(no rays/s line on stderr)}"
    done
    pov_median=$(median "${pov_times[@]}")
    spec_median=$(median "${spec_times[@]}")
    ratio=$(ratio "$pov_median" "$spec_median")
    pov_cpu_median=$(median "${pov_cpus[@]}")
    spec_cpu_median=$(median "${spec_cpus[@]}")
    cpu_ratio=$(ratio "$pov_cpu_median" "$spec_cpu_median")
    echo "threads $t: load $(loadavg)"
    echo "threads $t: median povray $pov_median s, speculum $spec_median s, povray/speculum $ratio"
    echo "threads $t: median cpu povray $pov_cpu_median s, speculum $spec_cpu_median s, povray/speculum $cpu_ratio"
    # POV-Ray's own timers and statistics of the last run: parse and trace seconds, rays traced.
    awk 'function secs(line) { sub(/.*\(/, "", line); sub(/ seconds\).*/, "", line); return line }
         /Parse Time:/ { parse = secs($0) }
         /Trace Time:/ { trace = secs($0) }
         /^Rays:/ { rays = $2 }
         /^Shadow Ray Tests:/ { shadow = $4 }
         END { printf "    povray (own timers, last run): parse %s s, trace %s s; %.1f M rays (camera and reflected %.1f M, shadow %.1f M), %.1f M rays/s of trace time\n",
                      parse, trace, (rays + shadow) / 1e6, rays / 1e6, shadow / 1e6, (trace > 0 ? (rays + shadow) / 1e6 / trace : 0) }' "$work/pov.log"
    grep -E '^(Pixels|Rays|Shadow Ray Tests|Reflected Rays):' "$work/pov.log" \
        | sed 's/  */ /g; s/^/    povray (last run) /' || true
    echo
    summary+="threads $t: wall povray $pov_median s, speculum $spec_median s, povray/speculum $ratio;"
    summary+=" cpu povray $pov_cpu_median s, speculum $spec_cpu_median s, povray/speculum $cpu_ratio"$'\n'
    summary+="    last speculum run: $rays_line"$'\n'
done

echo "summary (medians of $runs runs; wall and cpu time of each whole program, scene loading and PNG writing included):"
printf '%s' "$summary"
[ -z "$keep" ] || echo "kept: $work/scene.pov, $work/pov.png, $work/speculum.png, logs"
