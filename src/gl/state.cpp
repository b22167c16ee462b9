// Applies a PipelineState in full.
#include "gl/state.hpp"

namespace speculum::gl {

namespace {
void enable(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }
constexpr int kMaxClipDistances = 8;

GLenum compareEnum(Compare c) {
    switch (c) {
        case Compare::Less: return GL_LESS;
        case Compare::LessEqual: return GL_LEQUAL;
        case Compare::Equal: return GL_EQUAL;
        case Compare::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum stencilOpEnum(StencilOp op) {
    switch (op) {
        case StencilOp::Keep: return GL_KEEP;
        case StencilOp::Increment: return GL_INCR;
        case StencilOp::Decrement: return GL_DECR;
    }
    return GL_KEEP;
}
}  // namespace

void apply(const PipelineState& s) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.target.framebuffer);
    glViewport(0, 0, s.target.width, s.target.height);
    enable(GL_DEPTH_TEST, s.depth.test);
    glDepthFunc(compareEnum(s.depth.compare));
    glDepthMask(s.depth.write ? GL_TRUE : GL_FALSE);
    const GLboolean c = s.color_write ? GL_TRUE : GL_FALSE;
    glColorMask(c, c, c, c);
    enable(GL_CULL_FACE, s.cull_back_faces);
    glCullFace(GL_BACK);
    setFrontFaceClockwise(s.front_face_clockwise);
    for (int i = 0; i < kMaxClipDistances; ++i) enable(GL_CLIP_DISTANCE0 + i, i < s.clip_distances);

    enable(GL_STENCIL_TEST, s.stencil.test);
    glStencilFunc(compareEnum(s.stencil.compare), s.stencil.ref, 0xFF);
    glStencilMask(s.stencil.write_mask);
    glStencilOp(GL_KEEP, GL_KEEP, stencilOpEnum(s.stencil.on_pass));

    switch (s.blend) {
        case BlendMode::Off:
            glDisable(GL_BLEND);
            // A dual-source factor left set fails every later draw into several draw buffers
            // (SSR's inputs), blending on or off (INVALID_OPERATION in Mesa).
            glBlendFunc(GL_ONE, GL_ZERO);
            break;
        case BlendMode::DualSourceOver:
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFunc(GL_ONE, GL_SRC1_COLOR);
            break;
        case BlendMode::AlphaOver:
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
            break;
        case BlendMode::Add:
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
            break;
    }
    enable(GL_SCISSOR_TEST, s.scissor.enabled);
    if (s.scissor.enabled) glScissor(s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height);
    const bool biased = s.depth_bias.factor != 0.0f || s.depth_bias.units != 0.0f;
    enable(GL_POLYGON_OFFSET_FILL, biased);
    glPolygonOffset(s.depth_bias.factor, s.depth_bias.units);
    enable(GL_FRAMEBUFFER_SRGB, s.target.encode_srgb);
}

void clearColor(TargetState target, glm::vec3 color) {
    apply(presets::opaque(target));
    glClearColor(color.r, color.g, color.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void clearDepth(TargetState target) {
    PipelineState open = presets::opaque(target);
    open.color_write = false;
    apply(open);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
}

void clearDepthStencil(TargetState target) {
    PipelineState open = presets::opaque(target);
    open.color_write = false;
    open.stencil.write_mask = 0xFF;
    apply(open);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void enableSeamlessCubeMaps() { glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS); }

bool hasCurrentContext() { return glGetString(GL_VERSION) != nullptr; }

void clearAll(TargetState target, glm::vec3 color) {
    PipelineState open = presets::opaque(target);
    open.stencil.write_mask = 0xFF;
    apply(open);
    glClearColor(color.r, color.g, color.b, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

}  // namespace speculum::gl
