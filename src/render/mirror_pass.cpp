// Mirror stencil mark, depth reset and surface passes.
#include "render/mirror_pass.hpp"

#include "gl/state.hpp"
#include "shaders/common.glsl"

namespace speculum {

namespace {

gl::PipelineState baseState(const DrawContext& ctx, const MirrorPassInput& in) {
    gl::PipelineState s = gl::presets::opaque(ctx.target);
    s.cull_back_faces = false;  // the mirror's front is decided by the eye's side, not the winding
    s.clip_distances = in.view.clipPlaneCount();
    if (ctx.options.scissor && ctx.options.stencil)
        s.scissor = {true, in.rect.x0, in.rect.y0, in.rect.width(), in.rect.height()};
    return s;
}

// Whether the mark writes the reflection's background (a plain colour, no sky pass over it).
bool backgroundInMark(const DrawContext& ctx) { return ctx.sky_cube == 0 && !keepsStencilLevels(ctx); }

// The surface's blend over its reflection, the same for both methods (mesh.frag).
void setBlend(const gl::Program& program, const Mirror& mirror) {
    program.set("u_reflectivity", mirror.reflectivity);
    program.set("u_tint", mirror.tint);
    program.set("u_fresnel", mirror.fresnel ? 1 : 0);
}

}  // namespace

void runMirrorMark(const DrawContext& ctx, const MirrorPassInput& in) {
    if (!ctx.options.stencil) return;  // nothing confines the reflection
    gl::PipelineState s = baseState(ctx, in);
    s.depth = {.test = true, .compare = gl::Compare::Less, .write = false};
    // The reflection's background, written where the mark is set (each marked sample, no more):
    // under a sky cube the reflection's sky pass covers every pixel left at the far plane, so
    // none is written; in the stencil levels view the reset writes it, as it always did.
    const bool background = backgroundInMark(ctx);
    s.color_write = background;
    s.stencil = {.test = true, .compare = gl::Compare::Equal, .ref = in.stencil_level, .write_mask = 0xFF,
                 .on_pass = gl::StencilOp::Increment};
    gl::apply(s);
    ctx.uniforms.bindSlot(in.view_block);
    const gl::Program& program =
        ctx.programs.get(background ? ProgramId::DepthBackground : ProgramId::DepthOnly, in.view.clipPlaneCount());
    program.use();
    if (background) program.set("u_background", ctx.background);
    drawObject(ctx, program, in.view, in.mirror);
}

void runMirrorDepthReset(const DrawContext& ctx, const MirrorPassInput& in, const ScreenRect& pixels) {
    // Without a stencil there is no region to reset: the reflection is drawn over the whole view
    // against the depth already there, as the textbook's first attempt does.
    if (!ctx.options.stencil) return;
    gl::PipelineState s = baseState(ctx, in);
    if (ctx.options.scissor) s.scissor = {true, pixels.x0, pixels.y0, pixels.width(), pixels.height()};
    s.depth = {.test = true, .compare = gl::Compare::Always, .write = true};
    s.stencil = {.test = true, .compare = gl::Compare::Equal, .ref = in.stencil_level + 1, .write_mask = 0x00,
                 .on_pass = gl::StencilOp::Keep};
    // The mark wrote the background, but in the stencil levels view (whose siblings stay at L+1).
    s.color_write = ctx.sky_cube == 0 && !backgroundInMark(ctx);
    gl::apply(s);
    ctx.uniforms.bindSlot(in.view_block);
    const gl::Program& program = ctx.programs.get(ProgramId::DepthFar, in.view.clipPlaneCount());
    program.use();
    program.set("u_background", ctx.background);
    drawObject(ctx, program, in.view, in.mirror);
}

void runMirrorSurface(const DrawContext& ctx, const MirrorPassInput& in) {
    gl::PipelineState s = baseState(ctx, in);
    s.color_write = ctx.options.blend;  // without blending the mirror shows no surface of its own
    s.blend = gl::BlendMode::DualSourceOver;
    // Into the displayed image, the same blend in the shader, reading the reflection's radiance
    // at this pixel from the target it was drawn in.
    const bool displayed = ctx.output == Output::DisplayedImage;
    if (displayed) s.blend = gl::BlendMode::Off;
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
    const Mirror& mirror = *ctx.scene.objects.at(static_cast<std::size_t>(in.mirror)).mirror;
    if (displayed) gl::bindTextureUnit(gpu::kReflectionUnit, ctx.reflected_radiance);
    SurfaceDrawer(ctx, SurfaceKind::MirrorSurface, [&](const gl::Program& program) { setBlend(program, mirror); })
        .drawObject(in.view, in.mirror);
    if (displayed) gl::bindTextureUnit(gpu::kReflectionUnit, 0);
}

void runTextureMirrorSurface(const DrawContext& ctx, const TextureSurfaceInput& in) {
    const MirrorPassInput& m = in.mirror;
    gl::PipelineState s = gl::presets::opaque(ctx.target);
    s.cull_back_faces = false;  // as the stencil mirror's: the eye's side decides
    s.clip_distances = m.view.clipPlaneCount();
    if (ctx.options.stencil)
        s.stencil = {.test = true, .compare = keepsStencilLevels(ctx) ? gl::Compare::LessEqual : gl::Compare::Equal,
                     .ref = m.stencil_level, .write_mask = 0x00, .on_pass = gl::StencilOp::Keep};
    s.scissor = scissorFor(m.view, ctx.options);
    gl::apply(s);
    ctx.uniforms.bindSlot(m.view_block);
    const Mirror& mirror = *ctx.scene.objects.at(static_cast<std::size_t>(m.mirror)).mirror;
    // The debug views show the texture or its radii in the image itself, not in probe faces.
    const bool image = ctx.output != Output::ProbeFace;
    const int debug = !image                                               ? 0
                      : ctx.options.debug_view == DebugView::ReflectionTexture ? 1
                      : ctx.options.debug_view == DebugView::BlurRadius        ? 2
                                                                               : 0;
    // The view shades in its mirror world (R of its chain); the texture's view takes the world.
    const glm::mat4 from_surface = in.reflection.worldToClip() * glm::inverse(m.view.reflection);
    const auto prepare = [&](const gl::Program& program) {
        setBlend(program, mirror);
        const ScreenRect& r = in.texture_rect;
        program.set("u_reflection_rect", glm::vec4(r.x0, r.y0, r.width(), r.height()));
        program.set("u_reflection_extent", in.extent);
        program.set("u_distortion", mirror.distortion);
        program.set("u_reflection_blurred", mirror.roughness > 0.0f ? 1 : 0);
        program.set("u_reflection_debug", debug);
        program.set("u_reflection_from_surface", from_surface);
        program.set("u_surface_from_reflection", glm::inverse(from_surface));
    };
    in.reflection_texture.bind(gpu::kReflectionUnit);
    in.reflection_depth.bind(gpu::kReflectionDepthUnit);
    SurfaceDrawer(ctx, SurfaceKind::MirrorTexture, prepare).drawObject(m.view, m.mirror);
    gl::bindTextureUnit(gpu::kReflectionUnit, 0);
    gl::bindTextureUnit(gpu::kReflectionDepthUnit, 0);
}

}  // namespace speculum
