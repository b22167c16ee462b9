// Probe capture: six passes (each a full view: planar mirrors are reflected in it) or one
// layered pass (a geometry shader picks gl_Layer; mirrors are drawn as their base surfaces, since
// their stencil passes are per face).
#include "render/probe_pass.hpp"

#include "gl/debug.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gl/framebuffer.hpp"
#include "gl/state.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"

namespace speculum {

unsigned facesToUpdate(ProbeState& state, ProbeUpdate update) {
    if (!state.valid) return kAllCubeFaces;  // every mode renders all six faces the first time
    switch (update) {
        case ProbeUpdate::EveryFrame: return kAllCubeFaces;
        case ProbeUpdate::Once: return 0;
        case ProbeUpdate::RoundRobin: {
            const int face = state.next_face;
            state.next_face = (state.next_face + 1) % 6;
            return 1u << face;
        }
    }
    return 0;
}

unsigned levelsNeeded(const Object& object, int levels) {
    const int last = levels - 1;
    float roughest = 0.0f;
    bool diffuse = false;
    for (const MeshPart& part : object.parts) {
        const Material& m = part.material;
        if (m.unlit) continue;
        roughest = std::max(roughest, m.roughness);  // a roughness texture only scales it down
        diffuse = diffuse || m.metallic < 1.0f || m.metallic_roughness_texture >= 0;
    }
    const int top = std::min(last, static_cast<int>(std::ceil(roughest * static_cast<float>(last) - 1e-4f)));
    unsigned mask = 0;
    for (int level = 0; level <= top; ++level) mask |= 1u << level;
    if (diffuse) mask |= 1u << last;
    return mask | 1u;
}

void syncProbeStates(std::vector<ProbeState>& states, const Scene& scene) {
    std::vector<ProbeState> next;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (!o.probe) continue;
        ProbeState* existing = nullptr;
        for (ProbeState& s : states)
            if (s.object == static_cast<int>(i) && s.resolution == o.probe->resolution) existing = &s;
        if (existing) {
            next.push_back(std::move(*existing));
            continue;
        }
        ProbeState s;
        s.object = static_cast<int>(i);
        s.resolution = o.probe->resolution;
        s.cube = makeRadianceCube(s.resolution);
        s.depth = gl::Renderbuffer::create();
        s.depth.storage(GL_DEPTH24_STENCIL8, s.resolution, s.resolution);
        gl::checkAllocation("probe depth buffer of " + o.name);
        s.framebuffer = gl::Framebuffer::create();
        next.push_back(std::move(s));
    }
    states = std::move(next);
}

void runProbeCaptureLayered(const ProbeCaptureInput& in) {
    const DrawContext& ctx = in.ctx;
    const Object& probe_object = ctx.scene.objects.at(static_cast<std::size_t>(in.state.object));
    if (!in.state.depth_cube) in.state.depth_cube = makeCubeTexture(in.state.resolution, 1, GL_DEPTH24_STENCIL8);
    const GLuint fbo = in.state.framebuffer.id();
    in.state.framebuffer.attach(GL_COLOR_ATTACHMENT0, in.state.cube.radiance, 0);
    in.state.framebuffer.attach(GL_DEPTH_STENCIL_ATTACHMENT, in.state.depth_cube, 0);
    gl::checkFramebufferComplete(fbo, "objects." + probe_object.name + ".probe");
    const gl::TargetState target{fbo, in.state.resolution, in.state.resolution};
    gl::clearAll(target, in.clear_radiance);

    View faces[6];
    glm::mat4 face_view_projection[6], face_sky_from_clip[6];
    for (int f = 0; f < 6; ++f) {
        faces[f] = cubeFaceView(in.centre, f, in.state.resolution, in.probe.near, in.probe.far);
        face_view_projection[f] = faces[f].worldToClip();
        face_sky_from_clip[f] = faces[f].skyFromClip();
    }
    gl::apply(gl::presets::opaque(target));
    ctx.uniforms.bind(faces[0], ctx.scene, ctx.options);  // eye and lights; each face's matrix below
    int mask = 0;  // the faces the object being drawn may be seen in
    SurfaceDrawer drawer(ctx, SurfaceKind::Layered, [&](const gl::Program& program) {
        program.set("u_face_view_projection[0]", std::span<const glm::mat4>(face_view_projection));
        program.set("u_face_mask", mask);
    });
    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
        if (static_cast<int>(i) == in.state.object) continue;
        const Object& object = ctx.scene.objects[i];
        // Only the faces whose frustum may see the object.
        mask = 0;
        for (int f = 0; f < 6; ++f)
            if (in.faces & (1u << f) &&
                (!ctx.options.cull || boxMayBeVisible(ctx.scene.objectBounds(object), object.modelMatrix(),
                                                      faces[f].cull_planes.data(), 6)))
                mask |= 1 << f;
        if (!mask) {
            ctx.stats.culled_objects += 1;
            continue;
        }
        drawer.drawObject(faces[0], static_cast<int>(i), /*per_part_culling=*/true, PartFilter::Opaque);
    }
    if (ctx.sky_cube) {
        gl::apply(gl::presets::sky(target));
        const gl::Program& sky_program = ctx.programs.get(ProgramId::SkyboxLayered);
        sky_program.use();
        sky_program.set("u_face_sky_from_clip[0]", std::span<const glm::mat4>(face_sky_from_clip));
        gl::bindTextureUnit(gpu::kEnvironmentUnit, ctx.sky_cube);
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
    }
    // Blended parts after the sky, back to front from the probe's centre: one eye for all six
    // faces, so one order serves them (each face's mask as above).
    std::vector<bool> skip(ctx.scene.objects.size(), false);
    skip[static_cast<std::size_t>(in.state.object)] = true;
    const std::vector<BlendedPart> parts = sortedBlendedParts(ctx, faces[0], skip);
    if (!parts.empty()) {
        gl::apply(gl::presets::transparent(target));
        mask = int(in.faces & kAllCubeFaces);  // the view block bound above still holds faces[0]
        drawer.drawBlended(faces[0], parts);
    }
}

gl::TargetState bindProbeFace(ProbeState& state, int face, std::optional<glm::vec3> clear_radiance,
                              const std::string& object_name) {
    gl::Framebuffer& fbo = state.framebuffer;
    fbo.attach(GL_DEPTH_STENCIL_ATTACHMENT, state.depth);
    fbo.attach(GL_COLOR_ATTACHMENT0, state.cube.radiance, 0, face);
    gl::checkFramebufferComplete(fbo.id(), "objects." + object_name + ".probe");
    const gl::TargetState target{fbo.id(), state.resolution, state.resolution};
    if (clear_radiance) gl::clearAll(target, *clear_radiance);
    else gl::clearDepthStencil(target);
    return target;
}

}  // namespace speculum
