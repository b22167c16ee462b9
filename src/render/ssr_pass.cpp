// Screen-space reflections: the copies of the camera's target, the Hi-Z pyramid, the trace and
// the resolve, each a full-screen pass with its inputs bound here and nowhere else.
#include "render/ssr_pass.hpp"

#include <algorithm>
#include <cmath>

#include "gl/debug.hpp"
#include "gl/state.hpp"
#include "render/profiler.hpp"
#include "render/programs.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {
// The SSR shaders' texture units (their layout(binding = ...)).
constexpr GLuint kDepthUnit = 0, kNormalUnit = 1, kColorUnit = 2, kWeightUnit = 3, kFallbackUnit = 4,
                 kReflectionUnit = 5;

gl::Texture texture2d(int levels, GLenum format, int width, int height, GLenum filter) {
    gl::Texture t(GL_TEXTURE_2D);
    t.storage(levels, format, width, height);
    t.setFilter(filter, GL_NEAREST);
    t.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    return t;
}

gl::Framebuffer colorTarget(const gl::Texture& texture, int level = 0) {
    gl::Framebuffer fb = gl::Framebuffer::create();
    fb.attach(GL_COLOR_ATTACHMENT0, texture, level);
    return fb;
}

void checkComplete(const gl::Framebuffer& fb, const char* what) {
    if (!fb.complete()) throw Error("", "", std::string("the GL driver could not make the screen-space reflections' ") + what);
}
}  // namespace

void HiZPyramid::ensure(int width, int height) {
    if (width == width_ && height == height_ && texture_) return;
    width_ = width;
    height_ = height;
    levels_ = 1;
    while (levels_ < kMaxLevels && (levelSize(width, levels_ - 1) > 1 || levelSize(height, levels_ - 1) > 1)) ++levels_;
    texture_ = texture2d(levels_, GL_R32F, width, height, GL_NEAREST_MIPMAP_NEAREST);
    gl::checkAllocation("Hi-Z pyramid");
    framebuffers_.clear();
    for (int level = 0; level < levels_; ++level) {
        framebuffers_.push_back(colorTarget(texture_, level));
        checkComplete(framebuffers_.back(), "Hi-Z level");
    }
}

void HiZPyramid::build(Programs& programs, GLuint empty_vertex_array, const gl::Texture& depth) {
    const gl::Program& program = programs.get(ProgramId::SsrPyramid);
    program.use();
    for (int level = 0; level < levels_; ++level) {
        gl::apply(gl::presets::fullscreen(
            {framebuffers_[std::size_t(level)].id(), levelSize(width_, level), levelSize(height_, level)}));
        // Level 0 copies the depth; each level above reads only the one below it, so that no level
        // is read and written at once.
        program.set("u_copy", level == 0 ? 1 : 0);
        if (level == 0) {
            depth.bind(kDepthUnit);
        } else {
            texture_.setLevelRange(level - 1, level - 1);
            texture_.bind(kDepthUnit);
        }
        gl::drawFullscreenTriangle(empty_vertex_array);
    }
    texture_.setLevelRange(0, levels_ - 1);
    gl::bindTextureUnit(kDepthUnit, 0);
}

std::vector<float> HiZPyramid::read(int level) const {
    std::vector<float> out(std::size_t(levelSize(width_, level)) * std::size_t(levelSize(height_, level)));
    texture_.readLevel(level, GL_RED, GL_FLOAT, out.size() * sizeof(float), out.data());
    return out;
}

void SsrPass::ensure(int width, int height, int trace_scale) {
    if (width == width_ && height == height_ && trace_scale == trace_scale_ && color_) return;
    width_ = width;
    height_ = height;
    trace_scale_ = trace_scale;
    trace_width_ = (width + trace_scale - 1) / trace_scale;
    trace_height_ = (height + trace_scale - 1) / trace_scale;
    color_levels_ = 1;
    while (color_levels_ < 8 && std::max(width, height) >> color_levels_ > 0) ++color_levels_;
    color_ = texture2d(color_levels_, GL_RGBA16F, width, height, GL_LINEAR_MIPMAP_LINEAR);
    color_.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    depth_ = texture2d(1, GL_DEPTH24_STENCIL8, width, height, GL_NEAREST);
    normal_ = texture2d(1, GL_RGBA16F, width, height, GL_NEAREST);
    weight_ = texture2d(1, GL_RGBA16F, width, height, GL_NEAREST);
    fallback_ = texture2d(1, GL_RGBA16F, width, height, GL_NEAREST);
    reflection_ = texture2d(1, GL_RGBA16F, trace_width_, trace_height_, GL_NEAREST);
    steps_ = texture2d(1, GL_R32F, trace_width_, trace_height_, GL_NEAREST);
    gl::checkAllocation("SSR targets");
    color_fb_ = colorTarget(color_);
    normal_fb_ = colorTarget(normal_);
    weight_fb_ = colorTarget(weight_);
    fallback_fb_ = colorTarget(fallback_);
    depth_fb_ = gl::Framebuffer::create();
    depth_fb_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_, 0);
    depth_fb_.setNoColorBuffers();
    trace_fb_ = colorTarget(reflection_);
    trace_fb_.attach(GL_COLOR_ATTACHMENT1, steps_, 0);
    trace_fb_.setDrawBuffers(2);
    for (const gl::Framebuffer* fb : {&color_fb_, &normal_fb_, &weight_fb_, &fallback_fb_, &depth_fb_, &trace_fb_})
        checkComplete(*fb, "SSR target");
    pyramid_.ensure(width, height);
}

void SsrPass::run(const DrawContext& ctx, const SsrInput& in) {
    const int w = in.camera.width, h = in.camera.height;
    const RenderOptions& o = ctx.options;
    ensure(w, h, o.ssr_half_resolution ? 2 : 1);
    ran_ = true;
    {
        // This frame's lit opaque colour (with the sky and mirrors), before any SSR: no history
        // to reproject, and the same frame always gives the same image.
        ScopedPass pass(ctx.profiler, "ssr_inputs");
        in.scene.blitAttachmentTo(0, color_fb_.id(), w, h);
        color_.generateMipmaps();
        in.scene.blitAttachmentTo(1, normal_fb_.id(), w, h);
        in.scene.blitAttachmentTo(2, weight_fb_.id(), w, h);
        in.scene.blitAttachmentTo(3, fallback_fb_.id(), w, h);
        in.scene.blitDepthTo(depth_fb_.id(), w, h);
    }
    {
        ScopedPass pass(ctx.profiler, "ssr_pyramid");
        pyramid_.build(ctx.programs, ctx.empty_vertex_array, depth_);
    }
    const glm::mat4& p = in.camera.projection;
    {
        ScopedPass pass(ctx.profiler, "ssr_trace");
        gl::apply(gl::presets::fullscreen({trace_fb_.id(), trace_width_, trace_height_}));
        const gl::Program& program = ctx.programs.get(ProgramId::SsrTrace);
        program.use();
        program.set("u_view", in.camera.view);
        program.set("u_projection", p);
        program.set("u_inverse_projection", glm::inverse(p));
        program.set("u_near", p[3][2] / (p[2][2] - 1.0f));
        program.set("u_size", glm::vec2(w, h));
        program.set("u_levels", pyramid_.levels());
        program.set("u_color_levels", color_levels_);
        program.set("u_thickness", o.ssr_thickness);
        program.set("u_max_steps", o.ssr_max_steps);
        program.set("u_max_roughness", o.ssr_max_roughness);
        program.set("u_trace_scale", trace_scale_);
        pyramid_.texture().bind(kDepthUnit);
        normal_.bind(kNormalUnit);
        color_.bind(kColorUnit);
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    }
    {
        ScopedPass pass(ctx.profiler, "ssr_resolve");
        gl::PipelineState state = gl::presets::fullscreen(ctx.target);
        const bool debug = o.debug_view == DebugView::ReflectionSource;
        state.blend = debug ? gl::BlendMode::Off : gl::BlendMode::Add;
        gl::apply(state);
        const gl::Program& program = ctx.programs.get(ProgramId::SsrResolve);
        program.use();
        program.set("u_max_roughness", o.ssr_max_roughness);
        program.set("u_debug", debug ? 1 : 0);
        program.set("u_trace_scale", trace_scale_);
        pyramid_.texture().bind(kDepthUnit);
        normal_.bind(kNormalUnit);
        weight_.bind(kWeightUnit);
        fallback_.bind(kFallbackUnit);
        reflection_.bind(kReflectionUnit);
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    }
    for (GLuint unit : {kDepthUnit, kNormalUnit, kColorUnit, kWeightUnit, kFallbackUnit, kReflectionUnit})
        gl::bindTextureUnit(unit, 0);
}

std::vector<float> SsrPass::lookups() const {
    if (!ran_) return {};
    std::vector<float> all(std::size_t(trace_width_) * std::size_t(trace_height_));
    steps_.readLevel(0, GL_RED, GL_FLOAT, all.size() * sizeof(float), all.data());
    std::vector<float> out;
    for (float x : all)
        if (x > 0.0f) out.push_back(x);
    return out;
}

}  // namespace speculum
