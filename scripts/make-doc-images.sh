#!/usr/bin/env bash
# Renders every picture in docs/ and the README with the project's own command, so that each
# one can be reproduced: the default scene, then each switch of the technique turned off.
# Usage: scripts/make-doc-images.sh [path/to/speculum]   (default: build/release/speculum)
set -euo pipefail
cd "$(dirname "$0")/.."
speculum=${1:-build/release/speculum}
out=docs/images
mkdir -p "$out"
size=640x360

render() {  # render NAME [SCENE] [--set ...]
    local name=$1
    shift
    "$speculum" render "$@" --size "$size" -o "$out/$name.png"
}

render default
render reflections-off --set render.reflections=false
render stencil-off --set render.stencil=false
render clip-plane-off --set render.clip_plane=false
render oblique --set render.clip_mode='"oblique"'
render flip-winding-off --set render.flip_winding=false
render blend-off --set render.blend=false
render reflect-lights-off --set render.reflect_lights=false
for depth in 0 1 2 3; do
    render "max-depth-$depth" --set render.max_depth=$depth
done
# A free-standing mirror seen from its back: one-sided (base material), two-sided (reflects the
# back side), and two-sided without the clip plane (the front teapot leaks in: osgreflect's case).
render fresnel --set objects.floor_mirror.mirror.fresnel=true --set objects.floor_mirror.mirror.reflectivity=0.3
back=(--set 'camera.position=[-0.5, 0.6, -4.5]' --set 'camera.target=[0.3, 0.9, 0]')
render two-sided-front scenes/two_sided_mirror.json
render small-mirror scenes/small_mirror.json
render stencil-off-open scenes/small_mirror.json --set render.stencil=false
render one-sided-back scenes/two_sided_mirror.json "${back[@]}" --set objects.mirror.mirror.two_sided=false
render two-sided-back scenes/two_sided_mirror.json "${back[@]}"
render two-sided-back-no-clip scenes/two_sided_mirror.json "${back[@]}" --set render.clip_plane=false
for depth in 1 2 6; do
    render "facing-mirrors-depth-$depth" scenes/facing_mirrors.json --set render.max_depth=$depth
done
"$speculum" render --size 1280x720 -o "$out/default-1280.png"
echo "pictures in $out"
