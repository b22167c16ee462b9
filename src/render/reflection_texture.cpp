// Reflection textures and their blur.
#include "render/reflection_texture.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gl/debug.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"

namespace speculum {

namespace {

int roundUp64(int n) { return (n + 63) / 64 * 64; }

// Mip levels of the blur's work textures: wide taps read the level whose texels are as wide as
// the gap between taps, so that a wide blur averages everything under it instead of aliasing.
constexpr int kWorkLevels = 6;

// Levels first_level and up of work texture `i`, each from the one below: colour averaged, blur radius
// the smallest of the four (reflection_blur.frag, DOWNSAMPLE), so that a coarse texel that
// holds any sharp texel is not gathered by a wide neighbour.
void buildPyramid(const DrawContext& ctx, ReflectionTexture& texture, int i, int first_level) {
    const gl::Program& down = ctx.programs.get(ProgramId::ReflectionDownsample);
    down.use();
    texture.work(i).bind(gpu::kSourceUnit);
    for (int level = first_level; level < kWorkLevels; ++level) {
        texture.work(i).setLevelRange(level - 1, level - 1);
        gl::apply(gl::presets::fullscreen(texture.workLevelTarget(i, level)));
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    }
    texture.work(i).setLevelRange(0, kWorkLevels - 1);
}

gl::Texture texture2d(GLenum format, int width, int height, int levels = 1) {
    gl::Texture t(GL_TEXTURE_2D);
    t.storage(levels, format, width, height);
    t.setFilter(levels > 1 ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR, GL_LINEAR);
    t.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    return t;
}

}  // namespace

void ReflectionTexture::ensure(int width, int height, int samples) {
    samples = gl::supportedSamples(samples);  // as the frame's own target takes render.msaa
    const bool fits = width <= capacity_width_ && height <= capacity_height_ &&
                      4 * width * height > capacity_width_ * capacity_height_;
    if (fits && samples == samples_ && draw_) {
        width_ = width;
        height_ = height;
        return;
    }
    width_ = width;
    height_ = height;
    samples_ = samples;
    capacity_width_ = roundUp64(width);
    capacity_height_ = roundUp64(height);
    const int w = capacity_width_, h = capacity_height_;
    const std::string what = "reflection texture " + std::to_string(w) + "x" + std::to_string(h);

    color_ = texture2d(GL_RGBA16F, w, h);
    depth_ = texture2d(GL_DEPTH24_STENCIL8, w, h);
    depth_.setFilter(GL_NEAREST, GL_NEAREST);
    for (int i = 0; i < 2; ++i) {
        work_[i] = texture2d(GL_RGBA16F, w, h, kWorkLevels);
        work_framebuffers_[i] = gl::Framebuffer::create();
        work_framebuffers_[i].attach(GL_COLOR_ATTACHMENT0, work_[i], 0);
        level_framebuffers_[i].clear();
        for (int level = 1; level < kWorkLevels; ++level) {
            level_framebuffers_[i].push_back(gl::Framebuffer::create());
            level_framebuffers_[i].back().attach(GL_COLOR_ATTACHMENT0, work_[i], level);
        }
    }
    average_ = texture2d(GL_RGBA16F, 1, 1);
    average_framebuffer_ = gl::Framebuffer::create();
    average_framebuffer_.attach(GL_COLOR_ATTACHMENT0, average_, 0);
    resolved_ = gl::Framebuffer::create();
    resolved_.attach(GL_COLOR_ATTACHMENT0, color_, 0);
    resolved_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_, 0);
    if (samples > 1) {
        color_samples_ = gl::Renderbuffer::create();
        depth_samples_ = gl::Renderbuffer::create();
        color_samples_.storage(GL_RGBA16F, w, h, samples);
        depth_samples_.storage(GL_DEPTH24_STENCIL8, w, h, samples);
        draw_ = gl::Framebuffer::create();
        draw_.attach(GL_COLOR_ATTACHMENT0, color_samples_);
        draw_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_samples_);
    } else {
        color_samples_.reset();
        depth_samples_.reset();
        draw_ = std::move(resolved_);
        resolved_ = gl::Framebuffer::create();
        resolved_.attach(GL_COLOR_ATTACHMENT0, color_, 0);
        resolved_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_, 0);
    }
    gl::checkAllocation(what);
    if (!draw_.complete() || !resolved_.complete() || !work_framebuffers_[0].complete() ||
        !average_framebuffer_.complete()) {
        draw_.reset();
        throw Error("", "", "the GL driver could not make a " + what + " with " + std::to_string(samples) + "x MSAA");
    }
}

void ReflectionTexture::resolve(bool with_depth) const {
    if (samples_ <= 1) return;
    if (with_depth)
        draw_.blitColorDepthTo(resolved_.id(), width_, height_);
    else
        draw_.blitColorTo(resolved_.id(), width_, height_);
}

ReflectionTexture& ReflectionTexturePool::get(int index) {
    while (static_cast<std::size_t>(index) >= textures_.size()) textures_.emplace_back();
    return textures_[std::size_t(index)];
}

const gl::Texture& runReflectionResolve(const DrawContext& ctx, ReflectionTexture& texture,
                                        const ReflectionResolveInput& in) {
    {
        ScopedPass pass(ctx.profiler, "reflection_resolve");
        // Depth serves the blur's radii and the bending's distances only.
        texture.resolve(in.mirror.roughness > 0.0f || in.mirror.distortion > 0.0f);
    }
    const float roughness = in.mirror.roughness;
    if (roughness <= 0.0f) return texture.color();

    ScopedPass pass(ctx.profiler, "reflection_blur");
    const glm::vec2 extent(texture.width(), texture.height());
    // f · γ (reflection_blur.frag): the focal length in texels, vertical, times the lobe's spread.
    const float focal_texels = in.reflection.projection[1][1] * 0.5f * extent.y;
    const float alpha = roughness * roughness;
    const float spread = 2.0f * 0.651f * alpha;
    const float eye_distance = std::max(std::abs(in.plane.signedDistance(in.parent.virtual_eye)), 1e-4f);

    const gl::Program& radius = ctx.programs.get(ProgramId::ReflectionRadius);
    // Over the whole texture, the margin beyond the reflection repeating its edge, so that the
    // coarser mip levels do not average in stale texels.
    gl::apply(gl::presets::fullscreen(texture.workTarget(0, /*whole=*/true)));
    radius.use();
    radius.set("u_extent", extent);
    radius.set("u_world_from_clip", glm::inverse(in.reflection.worldToClip()));
    radius.set("u_plane", in.plane.equation());
    radius.set("u_eye_distance", eye_distance);
    radius.set("u_spread_pixels", focal_texels * spread);
    // Six taps a side spread over 3σ, each from a pyramid level as wide as their gap: beyond 48
    // texels the pyramid's five levels above the first run out.
    radius.set("u_max_radius", 48.0f);
    texture.color().bind(gpu::kSourceUnit);
    texture.depth().bind(gpu::kReflectionDepthUnit);
    gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    gl::bindTextureUnit(gpu::kReflectionDepthUnit, 0);
    buildPyramid(ctx, texture, 0, 1);

    const bool uniform = in.mirror.blur == MirrorBlur::Uniform;
    if (uniform) {
        const gl::Program& average = ctx.programs.get(ProgramId::ReflectionAverage);
        gl::apply(gl::presets::fullscreen(texture.averageTarget()));
        average.use();
        average.set("u_extent", extent);
        texture.work(0).bind(gpu::kSourceUnit);
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    }

    const gl::Program& blur = ctx.programs.get(ProgramId::ReflectionBlur);
    blur.use();
    blur.set("u_extent", extent);
    blur.set("u_uniform", uniform ? 1 : 0);
    gl::bindTextureUnit(gpu::kReflectionAverageUnit, uniform ? texture.average().id() : 0);
    // At half resolution, which a blur wider than a texel does not miss: x into level 1 of
    // work 1, then y into level 1 of work 0. The surface reads level 0 of work 0 (sharp, with
    // the radii) and level 1 (blurred), and blends them by the radius.
    for (int pass_index = 0; pass_index < 2; ++pass_index) {
        gl::apply(gl::presets::fullscreen(texture.workLevelTarget(1 - pass_index, 1)));
        blur.set("u_direction", pass_index == 0 ? glm::vec2(1, 0) : glm::vec2(0, 1));
        texture.work(pass_index).bind(gpu::kSourceUnit);
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
        if (pass_index == 0) {
            buildPyramid(ctx, texture, 1, 2);
            blur.use();
        }
    }
    gl::bindTextureUnit(gpu::kReflectionAverageUnit, 0);
    gl::bindTextureUnit(gpu::kSourceUnit, 0);
    ctx.stats.draw_calls += (uniform ? 4 : 3) + (kWorkLevels - 1) + (kWorkLevels - 2);
    return texture.work(0);
}

}  // namespace speculum
