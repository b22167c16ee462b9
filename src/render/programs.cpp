// Program variants: the same files with different #defines.
#include "render/programs.hpp"

namespace speculum {

namespace {

gl::Program build(ProgramId id) {
    using gl::ShaderSource;
    const ShaderSource mesh_vert{GL_VERTEX_SHADER, "shaders/mesh.vert"};
    const ShaderSource mesh_frag{GL_FRAGMENT_SHADER, "shaders/mesh.frag"};
    const ShaderSource depth_frag{GL_FRAGMENT_SHADER, "shaders/depth.frag"};
    const ShaderSource layered_geom{GL_GEOMETRY_SHADER, "shaders/mesh_layered.geom"};
    const ShaderSource fullscreen{GL_VERTEX_SHADER, "shaders/fullscreen.vert"};
    const ShaderSource skybox_frag{GL_FRAGMENT_SHADER, "shaders/skybox.frag"};
    const ShaderSource skybox_geom{GL_GEOMETRY_SHADER, "shaders/skybox_layered.geom"};
    const ShaderSource blur_frag{GL_FRAGMENT_SHADER, "shaders/reflection_blur.frag"};
    switch (id) {
        case ProgramId::Surface: return gl::Program({mesh_vert, mesh_frag});
        case ProgramId::SurfaceLayered: return gl::Program({mesh_vert, layered_geom, mesh_frag}, {"LAYERED"});
        case ProgramId::SurfaceClearcoat: return gl::Program({mesh_vert, mesh_frag}, {"CLEARCOAT"});
        case ProgramId::SurfaceLayeredClearcoat:
            return gl::Program({mesh_vert, layered_geom, mesh_frag}, {"CLEARCOAT", "LAYERED"});
        case ProgramId::MirrorSurface: return gl::Program({mesh_vert, mesh_frag}, {"MIRROR_SURFACE"});
        case ProgramId::MirrorTexture: return gl::Program({mesh_vert, mesh_frag}, {"MIRROR_TEXTURE"});
        case ProgramId::ReflectionRadius: return gl::Program({fullscreen, blur_frag}, {"RADIUS"});
        case ProgramId::ReflectionAverage: return gl::Program({fullscreen, blur_frag}, {"AVERAGE"});
        case ProgramId::ReflectionDownsample: return gl::Program({fullscreen, blur_frag}, {"DOWNSAMPLE"});
        case ProgramId::ReflectionBlur: return gl::Program({fullscreen, blur_frag}, {"BLUR"});
        case ProgramId::DepthOnly: return gl::Program({mesh_vert, depth_frag});
        case ProgramId::DepthFar: return gl::Program({mesh_vert, depth_frag}, {"FAR_DEPTH"});
        case ProgramId::Skybox: return gl::Program({fullscreen, skybox_frag});
        case ProgramId::SkyboxLayered: return gl::Program({fullscreen, skybox_geom, skybox_frag}, {"LAYERED"});
        case ProgramId::Display: return gl::Program({fullscreen, {GL_FRAGMENT_SHADER, "shaders/display.frag"}});
        case ProgramId::CubeConvert:
            return gl::Program({fullscreen, {GL_FRAGMENT_SHADER, "shaders/cube_convert.frag"}});
        case ProgramId::Prefilter:
            return gl::Program({fullscreen, {GL_FRAGMENT_SHADER, "shaders/prefilter.frag"}});
        case ProgramId::DebugLines:
            return gl::Program({{GL_VERTEX_SHADER, "shaders/debug_lines.vert"}, {GL_FRAGMENT_SHADER, "shaders/debug_lines.frag"}});
        case ProgramId::DebugColor:
            return gl::Program({fullscreen, {GL_FRAGMENT_SHADER, "shaders/debug_color.frag"}});
        case ProgramId::Count: break;
    }
    return {};
}

}  // namespace

const gl::Program& Programs::get(ProgramId id) {
    auto& slot = programs_.at(static_cast<std::size_t>(id));
    if (!slot) slot.emplace(build(id));
    return *slot;
}

}  // namespace speculum
