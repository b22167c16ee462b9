// The scene pass.
#include "render/scene_pass.hpp"

#include "gl/state.hpp"

namespace speculum {

void runScenePass(const DrawContext& ctx, const ScenePassInput& in) {
    const View& view = in.view;
    gl::PipelineState state;  // depth LESS with writes, colour on, back faces culled
    state.clip_distances = static_cast<int>(view.clipDistancePlanes().size());
    if (ctx.options.stencil) {
        state.stencil.test = true;
        state.stencil.func = GL_EQUAL;
        state.stencil.ref = in.stencil_level;
    }
    state.scissor = scissorFor(view, ctx.options);
    gl::apply(state);
    ctx.uniforms.bind(view, ctx.scene, ctx.options);
    ctx.programs.surface.use();

    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
        const Object& object = ctx.scene.objects[i];
        if (static_cast<int>(i) == view.mirror_object || in.drawn_elsewhere[i]) continue;
        if (ctx.options.cull &&
            !boxMayBeVisible(ctx.scene.objectBounds(object), object.modelMatrix(), view.cull_planes.data(),
                             static_cast<int>(view.cull_planes.size()))) {
            ctx.stats.culled_objects += 1;
            continue;
        }
        // Mirrors are seen from behind as their base material, and double-sided materials
        // from both sides.
        const bool both_sides = object.mirror.has_value() ||
                                (!object.parts.empty() && object.parts.front().material.double_sided);
        both_sides ? glDisable(GL_CULL_FACE) : glEnable(GL_CULL_FACE);
        drawObject(ctx, ctx.programs.surface, view, object, /*set_material=*/true);
    }
}

}  // namespace speculum
