// Applies a PipelineState in full.
#include "gl/state.hpp"

namespace speculum::gl {

namespace {
void enable(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }
constexpr int kMaxClipDistances = 8;
}  // namespace

void apply(const PipelineState& s) {
    enable(GL_DEPTH_TEST, s.depth_test);
    glDepthFunc(s.depth_func);
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    const GLboolean c = s.color_write ? GL_TRUE : GL_FALSE;
    glColorMask(c, c, c, c);
    enable(GL_CULL_FACE, s.cull_back_faces);
    glCullFace(GL_BACK);
    setFrontFaceClockwise(s.front_face_clockwise);
    for (int i = 0; i < kMaxClipDistances; ++i) enable(GL_CLIP_DISTANCE0 + i, i < s.clip_distances);

    enable(GL_STENCIL_TEST, s.stencil.test);
    glStencilFunc(s.stencil.func, s.stencil.ref, s.stencil.read_mask);
    glStencilMask(s.stencil.write_mask);
    glStencilOp(s.stencil.stencil_fail, s.stencil.depth_fail, s.stencil.depth_pass);

    switch (s.blend) {
        case BlendMode::Off:
            glDisable(GL_BLEND);
            break;
        case BlendMode::DualSourceOver:
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFunc(GL_ONE, GL_SRC1_COLOR);
            break;
    }
    enable(GL_SCISSOR_TEST, s.scissor.enabled);
    if (s.scissor.enabled) glScissor(s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height);
}

void enableSeamlessCubeMaps() { glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS); }

bool hasCurrentContext() { return glGetString(GL_VERSION) != nullptr; }

void clearAll(glm::vec3 color) {
    PipelineState open;
    open.stencil.write_mask = 0xFF;
    apply(open);
    glClearColor(color.r, color.g, color.b, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

}  // namespace speculum::gl
