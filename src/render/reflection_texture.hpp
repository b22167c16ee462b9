// The texture method of planar reflections (three.js's Reflector, Unreal's planar reflection
// component): a mirror's reflected view drawn into its own offscreen target, multisampled as
// the image is, resolved into textures that its surface samples, and blurred there by the
// mirror's roughness.
#pragma once

#include <algorithm>
#include <deque>
#include <vector>

#include "render/draw_context.hpp"

namespace speculum {

class ReflectionTexture {
public:
    // Room for width × height pixels at `samples` per pixel. Textures are rounded up to 64 pixels
    // and kept while the reflection fits and fills more than a quarter of them, so that a mirror
    // moving on screen does not reallocate every frame.
    void ensure(int width, int height, int samples);
    gl::TargetState drawTarget() const { return {draw_.id(), width_, height_}; }
    // Multisampled pixels averaged into the colour texture, and the depth texture `with_depth`
    // (nothing when single-sampled: the view drew into them).
    void resolve(bool with_depth) const;
    // The share of the textures the reflection fills.
    glm::vec2 extent() const { return glm::vec2(width_, height_) / glm::vec2(capacity_width_, capacity_height_); }
    int width() const { return width_; }
    int height() const { return height_; }
    const gl::Texture& color() const { return color_; }
    const gl::Texture& depth() const { return depth_; }
    // The blur's work textures: radius-carrying colour (0), the first pass's result (1).
    const gl::Texture& work(int i) const { return work_[i]; }
    gl::Texture& work(int i) { return work_[i]; }
    // Its reflection's texels, or with `whole` all of it (the margin too).
    gl::TargetState workTarget(int i, bool whole = false) const {
        return {work_framebuffers_[i].id(), whole ? capacity_width_ : width_, whole ? capacity_height_ : height_};
    }
    // Level `level` (≥ 1) of work texture i, all of it, as a target.
    gl::TargetState workLevelTarget(int i, int level) const {
        return {level_framebuffers_[i][std::size_t(level - 1)].id(), std::max(1, capacity_width_ >> level),
                std::max(1, capacity_height_ >> level)};
    }
    const gl::Texture& average() const { return average_; }
    gl::TargetState averageTarget() const { return {average_framebuffer_.id(), 1, 1}; }

private:
    int width_ = 0, height_ = 0, capacity_width_ = 0, capacity_height_ = 0, samples_ = 0;
    gl::Framebuffer draw_;                      // where the view draws
    gl::Renderbuffer color_samples_, depth_samples_;  // multisampled only
    gl::Framebuffer resolved_;                  // colour and depth textures
    gl::Texture color_, depth_;
    gl::Texture work_[2];
    gl::Framebuffer work_framebuffers_[2];
    std::vector<gl::Framebuffer> level_framebuffers_[2];  // levels 1, 2, ... of each work texture
    gl::Texture average_;
    gl::Framebuffer average_framebuffer_;
};

// The frame's reflection textures, one per texture mirror node of a plan, reused between frames.
class ReflectionTexturePool {
public:
    ReflectionTexture& get(int index);

private:
    std::deque<ReflectionTexture> textures_;  // stable: a pass holds one while the next is added
};

struct ReflectionResolveInput {
    const View& reflection;  // the texture's view
    const View& parent;      // the view that sees the mirror
    const Mirror& mirror;
    Plane plane;             // the mirror plane in world space, its front towards the parent's eye
};

// Resolves the texture and, for a rough mirror, blurs it by each point's distance to the
// plane (or uniformly). Returns the texture that the mirror's surface reads.
const gl::Texture& runReflectionResolve(const DrawContext& ctx, ReflectionTexture& texture,
                                        const ReflectionResolveInput& in);

}  // namespace speculum
