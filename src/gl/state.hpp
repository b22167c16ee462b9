// The fixed-function state a pass needs, set in full when the pass begins (never toggled inline
// and restored from memory).
#pragma once

#include <epoxy/gl.h>

#include <glm/glm.hpp>

namespace speculum::gl {

struct StencilState {
    bool test = false;
    GLenum func = GL_ALWAYS;
    GLint ref = 0;
    GLuint read_mask = 0xFF;
    GLuint write_mask = 0x00;
    GLenum stencil_fail = GL_KEEP;
    GLenum depth_fail = GL_KEEP;
    GLenum depth_pass = GL_KEEP;
};

enum class BlendMode {
    Off,
    // dst = src0 + src1 · dst: per-pixel, per-channel weights from dual-source blending, for a
    // mirror surface laid over its reflection (weight and tint computed in the shader).
    DualSourceOver,
};

struct ScissorState {
    bool enabled = false;
    GLint x = 0, y = 0;
    GLsizei width = 0, height = 0;
};

struct PipelineState {
    bool depth_test = true;
    GLenum depth_func = GL_LESS;
    bool depth_write = true;
    bool color_write = true;
    bool cull_back_faces = true;
    bool front_face_clockwise = false;  // reflected geometry: det < 0 reverses the winding
    int clip_distances = 0;             // gl_ClipDistance[0..n) enabled
    StencilState stencil;
    BlendMode blend = BlendMode::Off;
    ScissorState scissor;
};

// Sets every field of `state`.
void apply(const PipelineState& state);

// Clears colour, depth (to 1) and stencil (to 0) of the bound framebuffer, whatever the write
// masks and scissor were: glClear honours them, so they are opened first.
void clearAll(glm::vec3 color);

// Cube maps filtered across face edges (every cube map the renderer samples).
void enableSeamlessCubeMaps();
// False when no GL context is current on this thread (glvnd then answers nothing).
bool hasCurrentContext();

// Per-draw changes inside a pass: winding depends on each part's transform, culling on its
// material (double-sided) and on whether it is a mirror.
inline void setFrontFaceClockwise(bool clockwise) { glFrontFace(clockwise ? GL_CW : GL_CCW); }
inline void setBackFaceCulling(bool cull) { cull ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE); }

}  // namespace speculum::gl
