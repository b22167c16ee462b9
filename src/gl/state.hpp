// The fixed-function state a pass needs, set in full when the pass begins (never toggled inline
// and restored from memory).
#pragma once

#include <epoxy/gl.h>

#include <cstdint>

#include <glm/glm.hpp>

namespace speculum::gl {

enum class Compare { Less, LessEqual, Equal, Always };

enum class StencilOp {
    Keep,
    Increment,  // level L → L + 1 (a mirror marked)
    Decrement,  // level L + 1 → L (a mirror's surface drawn over its reflection)
};

struct DepthState {
    bool test = true;
    Compare compare = Compare::Less;
    bool write = true;
};

// Pixels pass where `ref compare stencil` (all 8 bits read); those that also pass the depth
// test apply `on_pass`; the others keep their value.
struct StencilState {
    bool test = false;
    Compare compare = Compare::Always;
    int ref = 0;
    std::uint8_t write_mask = 0x00;
    StencilOp on_pass = StencilOp::Keep;
};

enum class BlendMode {
    Off,
    // dst = src0 + src1 · dst: per-pixel, per-channel weights from dual-source blending, for a
    // mirror surface laid over its reflection (weight and tint computed in the shader).
    DualSourceOver,
    // dst = src · src.a + dst · (1 − src.a) in colour, dst alpha kept: a transparent surface
    // (glTF BLEND) over what was drawn behind it, with straight (not premultiplied) alpha.
    AlphaOver,
    // dst = src + dst, signed in a float target: a correction added to what was drawn (SSR's
    // resolve swaps the fallback reflection for the traced one).
    Add,
};

// glPolygonOffset: depth pushed away by factor · (depth slope) + units · (the smallest depth
// step), for shadow maps, whose texels would otherwise shadow the surface they sample.
struct DepthBias {
    float factor = 0.0f;
    float units = 0.0f;
};

struct ScissorState {
    bool enabled = false;
    GLint x = 0, y = 0;
    GLsizei width = 0, height = 0;
};

// The framebuffer a pass draws into and its viewport [0, width) × [0, height).
struct TargetState {
    GLuint framebuffer = 0;
    int width = 0, height = 0;
    // An sRGB attachment that encodes what is written (GL_FRAMEBUFFER_SRGB on while drawing
    // into it): the display transform's transfer function, done where the colour is stored.
    bool encode_srgb = false;
};

struct PipelineState {
    TargetState target;
    DepthState depth;
    bool color_write = true;
    bool cull_back_faces = true;
    bool front_face_clockwise = false;  // reflected geometry: det < 0 reverses the winding
    int clip_distances = 0;             // gl_ClipDistance[0..n) enabled
    StencilState stencil;
    BlendMode blend = BlendMode::Off;
    ScissorState scissor;
    DepthBias depth_bias;               // none unless set
};

// The states the passes start from, each named for what it draws into `target`. (Built field by
// field: GCC's -Wextra warns about designated initialisers that leave members to their defaults.)
namespace presets {
// Opaque geometry: depth test LESS with writes, back faces culled, no stencil, no blending.
inline PipelineState opaque(TargetState target) {
    PipelineState s;
    s.target = target;
    return s;
}
// The sky behind everything: where the depth is still at the far plane, no depth writes.
inline PipelineState sky(TargetState target) {
    PipelineState s = opaque(target);
    s.depth = {.test = true, .compare = Compare::LessEqual, .write = false};
    s.cull_back_faces = false;
    return s;
}
// Transparent geometry over the opaque: depth-tested against it, writing no depth (so that the
// transparent surfaces behind, drawn first, stay visible), both faces' culling per part.
inline PipelineState transparent(TargetState target) {
    PipelineState s = opaque(target);
    s.depth = {.test = true, .compare = Compare::Less, .write = false};
    s.blend = BlendMode::AlphaOver;
    return s;
}
// A full-screen triangle over everything (cube face conversion and prefiltering).
inline PipelineState fullscreen(TargetState target) {
    PipelineState s = opaque(target);
    s.depth = {.test = false, .compare = Compare::Always, .write = false};
    s.cull_back_faces = false;
    return s;
}
// A full-screen overlay blended where the stencil holds `level` (the stencil-levels view).
inline PipelineState overlayAtLevel(TargetState target, int level) {
    PipelineState s = fullscreen(target);
    s.stencil = {.test = true, .compare = Compare::Equal, .ref = level, .write_mask = 0x00, .on_pass = StencilOp::Keep};
    s.blend = BlendMode::DualSourceOver;
    return s;
}
// Lines over the image, depth-tested against it (the reflected-frusta view).
inline PipelineState lines(TargetState target) { return sky(target); }
// Depth from a light: both faces (single-sided quads cast shadows too), no colour, biased.
inline PipelineState shadowCaster(TargetState target, DepthBias bias) {
    PipelineState s = opaque(target);
    s.color_write = false;
    s.cull_back_faces = false;
    s.depth_bias = bias;
    return s;
}
}  // namespace presets

// Sets every field of `state`.
void apply(const PipelineState& state);

// Clears colour, depth (to 1) and stencil (to 0) of `target`, whatever the write masks and
// scissor were: glClear honours them, so they are opened first.
void clearAll(TargetState target, glm::vec3 color);

// Clears the depth of `target` to 1 (a depth-only target: shadow maps).
void clearDepth(TargetState target);
// The colour attachment alone, to `color` (depth and stencil untouched).
void clearColor(TargetState target, glm::vec3 color);
// Depth to 1 and stencil to 0, the colour untouched.
void clearDepthStencil(TargetState target);

// Cube maps filtered across face edges (every cube map the renderer samples).
void enableSeamlessCubeMaps();
// False when no GL context is current on this thread (glvnd then answers nothing).
bool hasCurrentContext();

// Per-draw changes inside a pass: winding depends on each part's transform, culling on its
// material (double-sided) and on whether it is a mirror.
inline void setFrontFaceClockwise(bool clockwise) { glFrontFace(clockwise ? GL_CW : GL_CCW); }
inline void setBackFaceCulling(bool cull) { cull ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE); }

}  // namespace speculum::gl
