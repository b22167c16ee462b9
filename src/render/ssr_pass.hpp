// Screen-space reflections for the camera's own view (docs/techniques.md#ssr): after its opaque
// scene pass, the frame's depth becomes a Hi-Z (min-depth) pyramid, each reflected ray is marched
// through it (Uludag, GPU Pro 5; the structure of FidelityFX SSSR), and the resolve swaps the
// probe or environment reflection the surface shader added for the traced one, by confidence.
#pragma once

#include <vector>

#include "gl/objects.hpp"
#include "render/draw_context.hpp"
#include "render/view.hpp"

namespace speculum {

class Programs;

// The min-depth mip chain: level 0 the depth itself (R32F), each level above the minimum of the
// 2 × 2 texels below it (and of the extra row or column where the level below is odd).
class HiZPyramid {
public:
    // At most kMaxLevels levels, down to 1 × 1.
    static constexpr int kMaxLevels = 10;
    void ensure(int width, int height);
    // Builds every level from `depth` (a depth texture or an R32F one, width × height).
    void build(Programs& programs, GLuint empty_vertex_array, const gl::Texture& depth);
    const gl::Texture& texture() const { return texture_; }
    int levels() const { return levels_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // Level `level` read back (width × height of that level, bottom row first).
    std::vector<float> read(int level) const;
    static int levelSize(int size, int level) { return std::max(1, size >> level); }

private:
    int width_ = 0, height_ = 0, levels_ = 0;
    gl::Texture texture_;
    std::vector<gl::Framebuffer> framebuffers_;  // one per level
};

struct SsrInput {
    const gl::Framebuffer& scene;  // the camera's target: radiance and SSR inputs (render_target.hpp)
    const View& camera;
};

class SsrPass {
public:
    // The pyramid, the trace and the resolve over `in`'s lit opaque colour, composited into
    // `ctx.target` (the same framebuffer), or the reflection-source view in its place.
    void run(const DrawContext& ctx, const SsrInput& in);
    // A frame without SSR: lookups() then has nothing to report.
    void skip() { ran_ = false; }
    // Depth lookups each traced pixel's ray took in the last frame (pixels without a ray left out).
    std::vector<float> lookups() const;
    const HiZPyramid& pyramid() const { return pyramid_; }

private:
    void ensure(int width, int height, int trace_scale);
    int width_ = 0, height_ = 0, color_levels_ = 0;
    int trace_scale_ = 1, trace_width_ = 0, trace_height_ = 0;  // 2: one ray per 2 × 2 pixels
    bool ran_ = false;  // in the last frame
    // Single-sampled copies of the camera target: colour (with its mip chain), depth and the inputs.
    gl::Texture color_, depth_, normal_, weight_, fallback_;
    gl::Framebuffer color_fb_, depth_fb_, normal_fb_, weight_fb_, fallback_fb_;
    HiZPyramid pyramid_;
    gl::Texture reflection_, steps_;  // the trace's output, one texel a ray: radiance and confidence; lookups
    gl::Framebuffer trace_fb_;
};

}  // namespace speculum
