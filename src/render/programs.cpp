// Program variants: the same files with different #defines.
#include "render/programs.hpp"

namespace speculum {

namespace {

// The programs built from mesh.frag, which has a SHADOWS variant.
bool readsShadows(ProgramId id) {
    switch (id) {
        case ProgramId::Surface:
        case ProgramId::SurfaceLayered:
        case ProgramId::SurfaceClearcoat:
        case ProgramId::SurfaceLayeredClearcoat:
        case ProgramId::MirrorSurface:
        case ProgramId::MirrorTexture:
        case ProgramId::SurfaceSsrGbuffer:
        case ProgramId::SurfaceClearcoatSsrGbuffer: return true;
        default: return false;
    }
}

// A program's shader files and defines.
struct Recipe {
    std::vector<gl::ShaderSource> sources;
    std::vector<std::string> defines;
};

Recipe recipe(ProgramId id) {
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
        case ProgramId::Surface: return Recipe{{mesh_vert, mesh_frag}};
        case ProgramId::SurfaceLayered: return Recipe{{mesh_vert, layered_geom, mesh_frag}, {"LAYERED"}};
        case ProgramId::SurfaceClearcoat: return Recipe{{mesh_vert, mesh_frag}, {"CLEARCOAT"}};
        case ProgramId::SurfaceLayeredClearcoat:
            return Recipe{{mesh_vert, layered_geom, mesh_frag}, {"CLEARCOAT", "LAYERED"}};
        case ProgramId::MirrorSurface: return Recipe{{mesh_vert, mesh_frag}, {"MIRROR_SURFACE"}};
        case ProgramId::MirrorTexture: return Recipe{{mesh_vert, mesh_frag}, {"MIRROR_TEXTURE"}};
        case ProgramId::ReflectionRadius: return Recipe{{fullscreen, blur_frag}, {"RADIUS"}};
        case ProgramId::ReflectionAverage: return Recipe{{fullscreen, blur_frag}, {"AVERAGE"}};
        case ProgramId::ReflectionDownsample: return Recipe{{fullscreen, blur_frag}, {"DOWNSAMPLE"}};
        case ProgramId::ReflectionBlur: return Recipe{{fullscreen, blur_frag}, {"BLUR"}};
        case ProgramId::DepthOnly: return Recipe{{mesh_vert, depth_frag}};
        case ProgramId::DepthFar: return Recipe{{mesh_vert, depth_frag}, {"FAR_DEPTH"}};
        case ProgramId::Skybox: return Recipe{{fullscreen, skybox_frag}};
        case ProgramId::SkyboxLayered: return Recipe{{fullscreen, skybox_geom, skybox_frag}, {"LAYERED"}};
        case ProgramId::Display: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/display.frag"}}};
        case ProgramId::CubeConvert:
            return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/cube_convert.frag"}}};
        case ProgramId::Prefilter:
            return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/prefilter.frag"}}};
        case ProgramId::DebugLines:
            return Recipe{{{GL_VERTEX_SHADER, "shaders/debug_lines.vert"}, {GL_FRAGMENT_SHADER, "shaders/debug_lines.frag"}}};
        case ProgramId::DebugColor:
            return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/debug_color.frag"}}};
        case ProgramId::SurfaceSsrGbuffer: return Recipe{{mesh_vert, mesh_frag}, {"SSR_GBUFFER"}};
        case ProgramId::SurfaceClearcoatSsrGbuffer: return Recipe{{mesh_vert, mesh_frag}, {"CLEARCOAT", "SSR_GBUFFER"}};
        case ProgramId::SsrPyramid: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_pyramid.frag"}}};
        case ProgramId::SsrTrace: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_trace.frag"}}};
        case ProgramId::SsrResolve: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_resolve.frag"}}};
        case ProgramId::Count: break;
    }
    return {};
}

}  // namespace

const gl::Program& Programs::get(ProgramId id) {
    const bool shadows = shadows_ && readsShadows(id);
    auto& slot = programs_[shadows ? 1 : 0].at(static_cast<std::size_t>(id));
    if (!slot) {
        Recipe r = recipe(id);
        if (shadows) r.defines.push_back("SHADOWS");
        slot.emplace(r.sources, r.defines);
    }
    return *slot;
}

}  // namespace speculum
