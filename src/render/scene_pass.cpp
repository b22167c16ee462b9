// The scene pass.
#include "render/scene_pass.hpp"

#include <algorithm>

#include "gl/state.hpp"
#include "shaders/common.glsl"

namespace speculum {

namespace {
// When mirrors keep their stencil levels (debug view), a view's passes draw where the stencil is
// at least its level: the deeper mirrors inside it then count as the usual EQUAL after DECR does.
gl::Compare levelTest(const DrawContext& ctx) {
    return keepsStencilLevels(ctx) ? gl::Compare::LessEqual : gl::Compare::Equal;
}

// `state` confined to the view's pixels: its clip planes, its stencil level, its scissor.
gl::PipelineState inView(const DrawContext& ctx, const ScenePassInput& in, gl::PipelineState state) {
    state.clip_distances = in.view.clipPlaneCount();
    if (ctx.options.stencil)
        state.stencil = {.test = true, .compare = levelTest(ctx), .ref = in.stencil_level, .write_mask = 0x00,
                         .on_pass = gl::StencilOp::Keep};
    state.scissor = scissorFor(in.view, ctx.options);
    return state;
}
}  // namespace

void runScenePass(const DrawContext& ctx, const ScenePassInput& in) {
    const View& view = in.view;
    gl::apply(inView(ctx, in, gl::presets::opaque(ctx.target)));
    ctx.uniforms.bindSlot(in.view_block);
    SurfaceDrawer drawer(ctx, in.ssr_gbuffer ? SurfaceKind::SsrGbuffer : SurfaceKind::Plain);

    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
        const Object& object = ctx.scene.objects[i];
        if (static_cast<int>(i) == view.hidden_object || in.drawn_elsewhere[i]) continue;
        if (ctx.options.cull &&
            !boxMayBeVisible(ctx.scene.objectBounds(object), object.modelMatrix(), view.cull_planes.data(),
                             static_cast<int>(view.cull_planes.size()))) {
            ctx.stats.culled_objects += 1;
            continue;
        }
        drawer.drawObject(view, static_cast<int>(i), /*per_part_culling=*/true, PartFilter::Opaque);
    }
}

void runBlendPass(const DrawContext& ctx, const ScenePassInput& in) {
    const View& view = in.view;
    std::vector<bool> skip(ctx.scene.objects.size(), false);
    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
        const Object& object = ctx.scene.objects[i];
        // Most objects have no blended part: they need no culling here.
        skip[i] = !hasBlendedParts(object) || static_cast<int>(i) == view.hidden_object || in.drawn_elsewhere[i] ||
                  (ctx.options.cull && !boxMayBeVisible(ctx.scene.objectBounds(object), object.modelMatrix(),
                                                        view.cull_planes.data(), static_cast<int>(view.cull_planes.size())));
    }
    const std::vector<BlendedPart> parts = sortedBlendedParts(ctx, view, skip);
    if (parts.empty()) return;
    gl::apply(inView(ctx, in, gl::presets::transparent(ctx.target)));
    ctx.uniforms.bindSlot(in.view_block);
    SurfaceDrawer(ctx, SurfaceKind::Plain).drawBlended(view, parts);
}

void runSkyboxPass(const DrawContext& ctx, const ScenePassInput& in) {
    if (!ctx.sky_cube) return;  // a colour environment is the clear colour
    // Behind everything: where the depth is still at the far plane.
    gl::PipelineState state = gl::presets::sky(ctx.target);
    if (ctx.options.stencil)
        state.stencil = {.test = true, .compare = levelTest(ctx), .ref = in.stencil_level, .write_mask = 0x00,
                         .on_pass = gl::StencilOp::Keep};
    state.scissor = scissorFor(in.view, ctx.options);
    gl::apply(state);
    ctx.uniforms.bindSlot(in.view_block);
    ctx.programs.get(ctx.output == Output::DisplayedImage ? ProgramId::SkyboxDisplayed : ProgramId::Skybox).use();
    gl::bindTextureUnit(gpu::kEnvironmentUnit, ctx.sky_cube);
    gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    ctx.stats.draw_calls += 1;
}

}  // namespace speculum
