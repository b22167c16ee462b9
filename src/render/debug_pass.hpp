// Debug views drawn over the finished main view, before the resolve.
//   stencil levels: each reflection level L ≥ 1 in its own false colour, blended over the image,
//   read from the stencil the mirror passes leave when RenderOptions::debug_view asks for it
//   (the surface pass then keeps level L+1 instead of returning it to L: see mirror_pass.cpp).
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "render/draw_context.hpp"

namespace speculum {

// The share of the false colour in a debug overlay pixel (the rest is the image).
inline constexpr float kDebugOverlayWeight = 0.5f;

// The false colour of reflection level `level` (1..8; other levels wrap), display values 0..1.
glm::vec3 stencilLevelColor(int level);

// For L = 1..max_level: a full-screen triangle where stencil == L, blending stencilLevelColor(L)
// over the image at kDebugOverlayWeight. Level 0 (nothing reflected) is left untouched. Reads
// the stencil, writes neither stencil nor depth.
void runStencilLevelsPass(const DrawContext& ctx, int max_level);

// Each reflected view's frustum as lines in `camera`'s view: the region of the world seen through
// its mirror (the camera frustum through the mirror's screen rectangle, reflected), from its near
// plane to a few mirror distances away, in its level's false colour. Depth-tested, no writes.
class ReflectedFrustaPass {
public:
    void run(const DrawContext& ctx, const View& camera, const std::vector<View>& reflected);

private:
    gl::Buffer vertices_;
    gl::VertexArray vertex_array_;
};

}  // namespace speculum
