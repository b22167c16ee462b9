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
# Environment maps: an HDR panorama and a cube map as skybox and reflections, roughness.
render env-equirect scenes/environment_spheres.json
render env-cubemap scenes/cubemap_skybox.json
render env-fresnel-off scenes/environment_spheres.json --set render.fresnel=false
render env-reflections-off scenes/environment_spheres.json --set render.reflections=false
# Dynamic probes: a room with two probe spheres, a wall mirror and an orbiting cube.
render probes scenes/probe_room.json
render probes-off scenes/probe_room.json --set render.probes=false
render probes-no-box scenes/probe_room.json --set 'objects.chrome_ball.probe={"resolution":128}'
render probes-layered scenes/probe_room.json --set 'render.probe_mode="layered"'
# What the chrome ball's probe sees, unfolded.
"$speculum" render scenes/probe_room.json --size 320x180 -o /tmp/speculum-doc-probe.png --dump-probes "$out/probe-dump"
cp "$out/probe-dump/chrome_ball_cross.png" "$out/probe-chrome-ball-cross.png"
rm -rf "$out/probe-dump" /tmp/speculum-doc-probe.png
# Update modes in motion: the cube orbits the chrome ball at 60°/s; frames 0, 3 and 6 at 1.5 frames
# a second (0°, 120°, 240°).
for mode in once round_robin every_frame; do
    "$speculum" render scenes/probe_room.json --size 320x180 --frames 7 --fps 1.5 \
        --set 'camera.position=[0.9, 1.3, 1.6]' --set 'camera.target=[-0.7, 0.7, -0.4]' --set camera.fov_y=35 \
        --set "objects.chrome_ball.probe.update=\"$mode\"" -o "/tmp/speculum-doc-$mode-%d.png"
    for f in 0 3 6; do mv "/tmp/speculum-doc-$mode-$f.png" "$out/update-$mode-$f.png"; done
    rm -f /tmp/speculum-doc-$mode-*.png
done
render debug-reflected-frusta --set 'render.debug_view="reflected_frusta"'
render debug-stencil-levels scenes/facing_mirrors.json --set 'render.debug_view="stencil_levels"'
"$speculum" render --size 1280x720 -o "$out/default-1280.png"
# Texture mirrors (docs/techniques.md): the floor as a texture at roughness 0 (the stencil's
# image), its resolution scales, a glossy floor by roughness, uniform against distance-driven
# blur and the blur radius, water with and without ripples.
floor_texture=(--set 'objects.floor_mirror.mirror.method="texture"' --set objects.floor_mirror.mirror.roughness=0)
render texture-floor "${floor_texture[@]}"
render texture-scale-0.5 "${floor_texture[@]}" --set objects.floor_mirror.mirror.resolution_scale=0.5
render texture-scale-0.25 "${floor_texture[@]}" --set objects.floor_mirror.mirror.resolution_scale=0.25
for roughness in 0.1 0.3 0.5; do
    render "glossy-$roughness" scenes/glossy_floor.json --set "objects.floor.mirror.roughness=$roughness"
done
render glossy-uniform-0.3 scenes/glossy_floor.json --set 'objects.floor.mirror.blur="uniform"'
render glossy-radius scenes/glossy_floor.json --set 'render.debug_view="blur_radius"'
render water scenes/water.json
render water-flat scenes/water.json --set objects.water.mirror.distortion=0 --set objects.water.material.normal_scale=0
# Screen-space reflections (docs/techniques.md#ssr): a smooth metal floor with its probe at its
# centre, under the probe alone, SSR over the probe, SSR alone (no probes, a black environment)
# and the source of each pixel's reflection; the SSR scene with no probe.
render ssr-probe-only scenes/ssr_parallax.json
render ssr-with-probe scenes/ssr_parallax.json --set render.ssr=true
render ssr-only scenes/ssr_parallax.json --set render.ssr=true --set render.probes=false --set 'environment.color=[0,0,0]'
render ssr-source scenes/ssr_parallax.json --set render.ssr=true --set 'render.debug_view="reflection_source"'
render ssr-floor scenes/ssr_floor.json
render ssr-floor-source scenes/ssr_floor.json --set 'render.debug_view="reflection_source"'
render ssr-thickness-1.5 scenes/ssr_floor.json --set render.ssr_thickness=1.5

# Ground truth (docs/ground-truth.md): the reference tracer against the rasterizer, per switch.
# Each comparison's picture goes to docs/images, its table to docs/images/compare-NAME.md.
compare() {  # compare NAME [SCENE] [--variant ...]
    local name=$1
    shift
    local dir
    dir=$(mktemp -d)
    "$speculum" compare "$@" --size 320x180 --spp 64 -o "$dir/out" > "$out/compare-$name.md"
    cp "$dir/out/compare.png" "$out/compare-$name.png"
    rm -rf "$dir"
}
compare default --variant stencil_off:render.stencil=false --variant clip_plane_off:render.clip_plane=false \
    --variant flip_winding_off:render.flip_winding=false --variant reflect_lights_off:render.reflect_lights=false \
    --variant max_depth_1:render.max_depth=1
compare probes scenes/probe_room.json --variant probes_off:render.probes=false \
    --variant no_box_projection:'objects.chrome_ball.probe={"resolution":128}' \
    --variant probe_32:objects.chrome_ball.probe.resolution=32
compare environment scenes/environment_spheres.json --variant fresnel_off:render.fresnel=false \
    --variant reflections_off:render.reflections=false
compare ssr scenes/ssr_parallax.json --variant ssr:render.ssr=true \
    --variant planar:'objects.floor.mirror={"reflectivity":1}'
# The viewer (docs/viewer.md), under a virtual display: the panel with the floor mirror switched
# to a rough texture mirror.
if command -v xvfb-run > /dev/null; then
    viewer_script=$(mktemp)
    printf '%s\n' 'select floor_mirror' 'set objects.floor_mirror.mirror.method "texture"' \
        'set objects.floor_mirror.mirror.roughness 0.3' 'frames 5' \
        "window-screenshot $out/viewer-texture-mirror.png" > "$viewer_script"
    xvfb-run -a -s "-screen 0 1280x1024x24" "$speculum" view --size 1280x720 --script "$viewer_script"
    rm -f "$viewer_script"
else
    echo "xvfb-run not found: the viewer's pictures are not made" >&2
fi
echo "pictures in $out"
