// The one set of render switches: the scene file's `render` section, `--set render.*` on the
// command line and the viewer's panel all edit this struct.
#pragma once

namespace speculum {

enum class ProbeMode {
    SixPass,  // one pass per cube face
    Layered,  // one pass for all six faces, gl_Layer chosen in a geometry shader
};

enum class ClipMode {
    ClipDistance,  // gl_ClipDistance against the mirror plane
    Oblique,       // Lengyel's oblique near plane
};

enum class DebugView {
    None,
    StencilLevels,    // each reflection level in a false colour, blended over the image
    ReflectedFrusta,  // each reflected camera's frustum (through its mirror) drawn as lines
    ReflectionTexture,  // texture mirrors show their reflection texture alone (no surface, no tint)
    BlurRadius,         // texture mirrors show their blur radius in false colour (0 to 48 texels)
    ReflectionSource,   // which reflection answered each pixel, in false colour (docs/techniques.md#ssr)
};

struct RenderOptions {
    bool reflections = true;     // master switch for every reflection
    bool stencil = true;         // keep each reflection inside its mirror
    bool clip_plane = true;      // drop what lies behind the mirror
    bool flip_winding = true;    // reflection reverses handedness: flip the front face
    bool blend = true;           // draw the mirror surface over its reflection
    bool reflect_lights = true;  // light the mirror world with mirrored lights
    ClipMode clip_mode = ClipMode::ClipDistance;
    int max_depth = 2;           // mirrors seen in mirrors, levels of reflection
    // The share of each mesh's triangles that views seen only in reflection draw (mirror levels,
    // probe faces): 1 draws them all; below, a simplified mesh (meshoptimizer).
    float reflection_lod = 1.0f;
    int msaa = 4;                // samples per pixel; 1 is off
    // Skip what a view cannot see before drawing it: objects and mesh clusters outside its
    // frustum (a reflection's through its mirror's screen bounds), and clusters facing away.
    bool cull = true;
    bool scissor = true;         // scissor each reflection pass to its mirror's screen rectangle
    bool probes = true;          // render dynamic probes (off: objects reflect the environment)
    ProbeMode probe_mode = ProbeMode::SixPass;
    bool fresnel = true;         // Schlick Fresnel on environment reflections (off: F0 alone)
    // Shadow maps for every light that casts shadows: off unless asked for, as in three.js
    // (WebGLRenderer.shadowMap.enabled) and Godot (a light's shadow_enabled), since they cost
    // every lit fragment a lookup; the default scene, the example scenes and models ask for them.
    bool shadows = false;
    int shadow_map_size = 2048;  // texels square of a 2D shadow map; a point light's faces are half
    bool ssr = false;                // screen-space reflections on the camera's view (Hi-Z traced)
    float ssr_max_roughness = 0.5f;  // surfaces rougher than this keep the probe or environment alone
    float ssr_thickness = 0.1f;      // world units a depth-buffer surface is assumed thick
    int ssr_max_steps = 128;         // depth lookups a ray may take: half Hi-Z, then a linear march (FidelityFX SSSR: 128)
    bool ssr_half_resolution = false;  // one ray per 2 × 2 pixels, shared by the four
    // StencilLevels shows each pixel's deepest reflection level; the mirror surface pass then
    // keeps its level instead of returning it (see docs/viewer.md for what that changes).
    DebugView debug_view = DebugView::None;
};

}  // namespace speculum
