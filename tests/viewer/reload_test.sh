#!/usr/bin/env bash
# Reload on change: while the viewer runs a script, this test writes a broken scene over the good
# one; the viewer keeps running and reports the error, then reloads when the file is fixed (a new
# colour, checked against a headless render), and again when the model it names is touched.
# Usage: reload_test.sh SPECULUM IMAGE_DIFF SOURCE_DIR WORK_DIR
set -euo pipefail
speculum=$1 image_diff=$2 source_dir=$3 work=$4

if ! command -v xvfb-run >/dev/null; then
    echo "SKIPPED: xvfb-run not found; install xvfb (scripts/install-deps.sh) to run the viewer tests"
    exit 0
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$source_dir/tests/viewer/scenes/reload_scene.json" scene.json
cp "$source_dir/assets/models/teapot.obj" teapot.obj

cat > script.txt <<'SCRIPT'
frames 2
screenshot before.png
signal ready-broken
wait-reload 120
expect-error
# Still running, the error shown in the window, the previous scene on screen.
frames 3
window-screenshot error-window.png
expect-error
signal ready-fixed
wait-reload 120
expect-ok
frames 2
screenshot after.png
touch teapot.obj
wait-reload 120
expect-ok
SCRIPT

wait_for() {  # a file the script signals, while the viewer still runs
    for _ in $(seq 1 600); do
        [[ -e $1 ]] && return 0
        kill -0 "$viewer" 2>/dev/null || { echo "viewer exited before $1"; cat viewer.log; exit 1; }
        sleep 0.2
    done
    echo "timed out waiting for $1"; cat viewer.log; exit 1
}

xvfb-run -a -s "-screen 0 1280x1024x24" "$speculum" view scene.json --no-vsync --size 480x270 \
    --script script.txt >viewer.log 2>&1 &
viewer=$!

wait_for ready-broken
# A truncated save, as an editor mid-write or a typo leaves it.
head -c 200 "$source_dir/tests/viewer/scenes/reload_scene.json" > scene.json.tmp && mv scene.json.tmp scene.json
wait_for ready-fixed
sed 's/"color": \[0.16, 0.17, 0.2\]/"color": [0.6, 0.2, 0.2]/' \
    "$source_dir/tests/viewer/scenes/reload_scene.json" > scene.json.tmp && mv scene.json.tmp scene.json

rc=0
wait "$viewer" || rc=$?
cat viewer.log
[[ $rc -eq 0 ]] || { echo "the viewer exited $rc"; exit 1; }
grep -q "reload failed" viewer.log || { echo "no reload error reported"; exit 1; }
grep -q "expected error shown" viewer.log || { echo "the error was not shown"; exit 1; }
[[ $(grep -c "reloaded" viewer.log) -ge 2 ]] || { echo "the fixed scene and the touched model did not both reload"; exit 1; }

"$speculum" render scene.json --size 480x270 -o render-fixed.png
"$image_diff" after.png render-fixed.png --max-mean 2
"$image_diff" after.png before.png --min-mean 1 || { echo "the fixed scene did not change the view"; exit 1; }
echo "reload test passed"
