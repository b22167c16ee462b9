// The three passes around one mirror's reflection (Kilgard, "Improving Shadows and Reflections
// via the Stencil Buffer"; nested levels counted in the stencil value):
//   mark:    where the mirror is visible at level L, stencil L → L+1, and the background colour
//   reset:   depth to the far plane where stencil == L+1, so the reflection can be drawn there;
//            planned only where something behind the mirror may have left nearer depth, and
//            only inside that object's screen bounds (depthResetRect in render/frame_plan.hpp)
//   surface: the mirror's own surface over its reflection, its depth written, stencil L+1 → L
#pragma once

#include "render/draw_context.hpp"

namespace speculum {

struct MirrorPassInput {
    const View& view;      // the view that sees the mirror (the parent of its reflection)
    int mirror;            // the mirror's object index
    int stencil_level;     // L: the level of `view`
    const ScreenRect& rect;  // the mirror's screen rectangle in `view`
    int view_block;          // the uniform slot holding `view` (ViewUniforms::writePlan)
};

void runMirrorMark(const DrawContext& ctx, const MirrorPassInput& in);
// Inside `pixels` (PlanNode::depth_reset_rect, within in.rect) where the scissor is on.
void runMirrorDepthReset(const DrawContext& ctx, const MirrorPassInput& in, const ScreenRect& pixels);
void runMirrorSurface(const DrawContext& ctx, const MirrorPassInput& in);

// A texture mirror's surface in the view that sees it, inside that view's stencil level,
// depth-tested as any opaque surface: its own shading blended with its reflection texture.
struct TextureSurfaceInput {
    const MirrorPassInput& mirror;
    const View& reflection;             // the texture's view
    const ScreenRect& texture_rect;     // the parent's pixels the texture covers
    const gl::Texture& reflection_texture;  // resolved (and blurred)
    const gl::Texture& reflection_depth;
    glm::vec2 extent;                   // the share of the texture it fills
};
void runTextureMirrorSurface(const DrawContext& ctx, const TextureSurfaceInput& in);

}  // namespace speculum
