// Mirror stencil mark, depth reset and surface passes.
#include "render/mirror_pass.hpp"

#include "gl/state.hpp"

namespace speculum {

namespace {

gl::PipelineState baseState(const DrawContext& ctx, const MirrorPassInput& in) {
    gl::PipelineState s = gl::presets::opaque(ctx.target);
    s.cull_back_faces = false;  // the mirror's front is decided by the eye's side, not the winding
    s.clip_distances = static_cast<int>(in.view.clipDistancePlanes().size());
    if (ctx.options.scissor && ctx.options.stencil)
        s.scissor = {true, in.rect.x0, in.rect.y0, in.rect.width(), in.rect.height()};
    return s;
}

}  // namespace

void runMirrorMark(const DrawContext& ctx, const MirrorPassInput& in) {
    if (!ctx.options.stencil) return;  // nothing confines the reflection
    gl::PipelineState s = baseState(ctx, in);
    s.depth = {.test = true, .compare = gl::Compare::Less, .write = false};
    s.color_write = false;
    s.stencil = {.test = true, .compare = gl::Compare::Equal, .ref = in.stencil_level, .write_mask = 0xFF,
                 .on_pass = gl::StencilOp::Increment};
    gl::apply(s);
    ctx.uniforms.bindSlot(in.view_block);
    const gl::Program& program = ctx.programs.get(ProgramId::DepthOnly);
    program.use();
    drawObject(ctx, program, in.view, in.mirror, /*set_material=*/false);
}

void runMirrorDepthReset(const DrawContext& ctx, const MirrorPassInput& in) {
    // Without a stencil there is no region to reset: the reflection is drawn over the whole view
    // against the depth already there, as the textbook's first attempt does.
    if (!ctx.options.stencil) return;
    gl::PipelineState s = baseState(ctx, in);
    s.depth = {.test = true, .compare = gl::Compare::Always, .write = true};
    s.color_write = false;
    s.stencil = {.test = true, .compare = gl::Compare::Equal, .ref = in.stencil_level + 1, .write_mask = 0x00,
                 .on_pass = gl::StencilOp::Keep};
    gl::apply(s);
    ctx.uniforms.bindSlot(in.view_block);
    const gl::Program& program = ctx.programs.get(ProgramId::DepthFar);
    program.use();
    drawObject(ctx, program, in.view, in.mirror, /*set_material=*/false);
}

void runMirrorSurface(const DrawContext& ctx, const MirrorPassInput& in) {
    gl::PipelineState s = baseState(ctx, in);
    s.color_write = ctx.options.blend;  // without blending the mirror shows no surface of its own
    s.blend = gl::BlendMode::DualSourceOver;
    if (ctx.options.stencil) {
        // Write the mirror's depth over the reflection's and return the stencil to level L.
        // The stencil levels debug view keeps L+1; deeper levels inside then stay too, so the
        // surface is drawn where the stencil is L+1 or more (GL_LEQUAL: ref ≤ stencil), as it
        // would be over levels returned to L+1.
        const bool keep_level = keepsStencilLevels(ctx);
        s.depth = {.test = true, .compare = gl::Compare::Always, .write = true};
        s.stencil = {.test = true,
                     .compare = keep_level ? gl::Compare::LessEqual : gl::Compare::Equal,
                     .ref = in.stencil_level + 1,
                     .write_mask = 0xFF,
                     .on_pass = keep_level ? gl::StencilOp::Keep : gl::StencilOp::Decrement};
    }  // else: an ordinary depth-tested surface over the reflection, which lies behind its plane
    gl::apply(s);
    ctx.uniforms.bindSlot(in.view_block);
    const gl::Program& program = ctx.programs.get(ProgramId::MirrorSurface);
    program.use();
    const Mirror& mirror = *ctx.scene.objects.at(static_cast<std::size_t>(in.mirror)).mirror;
    program.set("u_reflectivity", mirror.reflectivity);
    program.set("u_tint", mirror.tint);
    program.set("u_fresnel", mirror.fresnel ? 1 : 0);
    drawObject(ctx, program, in.view, in.mirror, /*set_material=*/true);
}

}  // namespace speculum
