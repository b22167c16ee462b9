// The scene pass: every visible object of one view, inside that view's stencil level.
#pragma once

#include <vector>

#include "render/draw_context.hpp"

namespace speculum {

struct ScenePassInput {
    const View& view;
    int stencil_level;                       // draw where stencil == level (with the stencil on)
    const std::vector<bool>& drawn_elsewhere;  // mirrors whose surface their own pass drew
    int view_block;                          // the uniform slot holding `view` (ViewUniforms::writePlan)
    bool ssr_gbuffer = false;                // the camera's view with render.ssr: also write SSR's inputs
};

void runScenePass(const DrawContext& ctx, const ScenePassInput& in);

// The environment cube map as the background of the same view, where nothing was drawn.
void runSkyboxPass(const DrawContext& ctx, const ScenePassInput& in);

// The view's blended (glTF BLEND) parts over everything opaque and the sky, back to front.
void runBlendPass(const DrawContext& ctx, const ScenePassInput& in);

}  // namespace speculum
