#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": clang, ASan, UBSan) and runs them (docs/fuzzing.md).
#
#   scripts/fuzz.sh [--replay | --keep-going] [target...]
#       targets: scene gltf glb obj hdr image (default: all)
#
# First every checked-in input of tests/fuzz/corpus/<target>/ is replayed once (the regression
# run); then, unless --replay, each target fuzzes for SPECULUM_FUZZ_SECONDS (default 60) from a
# writable copy of its corpus. A crash, sanitizer report, leak, hang (-timeout), or memory blow-up
# (-rss_limit_mb) is a finding: its input is kept under the work directory and the script exits 1.
# --keep-going fuzzes on after a finding (libFuzzer -fork=1) to collect several; not for CI.
#
# Environment: SPECULUM_FUZZ_SECONDS (per target; 0 = replay only), SPECULUM_FUZZ_WORK (default
# build/fuzz/work).
set -uo pipefail
cd "$(dirname "$0")/.."

replay_only=0
keep_going=()
case ${1:-} in
    --replay) replay_only=1; shift ;;
    --keep-going) keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1); shift ;;
esac
all_targets=(scene gltf glb obj hdr image)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

seconds=${SPECULUM_FUZZ_SECONDS:-60}
((seconds > 0)) || replay_only=1  # libFuzzer reads -max_total_time=0 as "no limit"
work=${SPECULUM_FUZZ_WORK:-build/fuzz/work}
bin=build/fuzz/tests/fuzz

# Per target: the largest input to generate. The seeds fit (the biggest .glb is 62 KB); larger
# limits make mutation slower. Replayed inputs are not cut.
declare -A max_len=([scene]=16384 [gltf]=16384 [glb]=65536 [obj]=20000 [hdr]=4096 [image]=4096)

cmake --preset fuzz >/dev/null || exit 2
cmake --build --preset fuzz || exit 2

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
# The targets write each input to a file in here; a crashing run cannot clean up after itself.
SPECULUM_FUZZ_SCRATCH=$(mktemp -d /dev/shm/speculum-fuzz.XXXXXX 2>/dev/null || mktemp -d)
export SPECULUM_FUZZ_SCRATCH
trap 'rm -rf "$SPECULUM_FUZZ_SCRATCH"' EXIT
# One input may take 10 s before it counts as a hang, 2 GiB before it counts as a memory blow-up.
common=(-timeout=10 -rss_limit_mb=2048)

# The part of a libFuzzer log worth reading: the error, the exception, Speculum's and the
# parsers' stack frames.
excerpt() {
    grep -E 'ERROR:|terminate called|what\(\)|runtime error|ALARM|out-of-memory|SUMMARY|Test unit written|#[0-9]+ .* in (speculum|stbi|tinygltf|tinyobj|LLVMFuzzerTestOneInput)' "$1" |
        awk '!seen[$0]++' | head -n 40
}

findings=()
for t in "${targets[@]}"; do
    if [[ ! -x $bin/fuzz_$t ]]; then echo "fuzz: unknown target '$t' (${all_targets[*]})" >&2; exit 2; fi
    corpus=tests/fuzz/corpus/$t
    out=$work/$t
    mkdir -p "$out/corpus" "$out/artifacts"
    before=$(ls "$out/artifacts" | wc -l)

    # Regression: each checked-in file once, whole (no -max_len), in one process.
    mapfile -t seeds < <(find "$corpus" -type f ! -name '*.md' | sort)
    if ((${#seeds[@]})); then
        echo "fuzz: $t: replaying ${#seeds[@]} checked-in inputs"
        if ! "$bin/fuzz_$t" "${common[@]}" -artifact_prefix="$out/artifacts/" "${seeds[@]}" \
                >"$out/replay.log" 2>&1; then
            excerpt "$out/replay.log"
            findings+=("$t: replay failed on $(grep -o 'Running: .*' "$out/replay.log" | tail -n 1 |
                       cut -d' ' -f2) (log: $out/replay.log)")
            continue
        fi
    fi
    ((replay_only)) && continue

    # Fuzzing: new inputs go to the work copy of the corpus, never into the repository.
    cp -r "$corpus/." "$out/corpus/"
    dict=()
    [[ -f tests/fuzz/$t.dict ]] && dict=(-dict="tests/fuzz/$t.dict")
    echo "fuzz: $t: fuzzing for ${seconds}s"
    if ! "$bin/fuzz_$t" "${common[@]}" "${dict[@]}" "${keep_going[@]}" -max_total_time="$seconds" \
            -max_len="${max_len[$t]}" -print_final_stats=1 -artifact_prefix="$out/artifacts/" \
            "$out/corpus" >"$out/fuzz.log" 2>&1; then
        excerpt "$out/fuzz.log"
    fi
    grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$out/fuzz.log" | tr '\n' ' '
    echo
    if (($(ls "$out/artifacts" | wc -l) > before)); then
        for f in $(ls -t "$out/artifacts" | head -n $(($(ls "$out/artifacts" | wc -l) - before))); do
            findings+=("$t: $out/artifacts/$f (replay: $bin/fuzz_$t $out/artifacts/$f; log: $out/fuzz.log)")
        done
    fi
done

if ((${#findings[@]})); then
    echo "fuzz: ${#findings[@]} finding(s):" >&2
    printf '  %s\n' "${findings[@]}" >&2
    exit 1
fi
echo "fuzz: no findings (${targets[*]})"
