// Program variants: the same files with different #defines.
#include "render/programs.hpp"

#include <algorithm>
#include <cassert>
#include <string>

namespace speculum {

namespace {

// A program's shader files and defines.
struct Recipe {
    std::vector<gl::ShaderSource> sources;
    std::vector<std::string> defines;
};

// The programs whose vertex stage is mesh.vert, which needs CLIP_PLANES (it stops at #error
// without).
bool drawsMeshes(ProgramId id) {
    return id == ProgramId::DepthOnly || id == ProgramId::DepthBackground || id == ProgramId::DepthFar ||
           id == ProgramId::DepthAlphaTest;
}

std::string clipPlanesDefine(int clip_planes) { return "CLIP_PLANES " + std::to_string(clip_planes); }

Recipe recipe(ProgramId id) {
    using gl::ShaderSource;
    const ShaderSource mesh_vert{GL_VERTEX_SHADER, "shaders/mesh.vert"};
    const ShaderSource depth_frag{GL_FRAGMENT_SHADER, "shaders/depth.frag"};
    const ShaderSource fullscreen{GL_VERTEX_SHADER, "shaders/fullscreen.vert"};
    const ShaderSource skybox_frag{GL_FRAGMENT_SHADER, "shaders/skybox.frag"};
    const ShaderSource skybox_geom{GL_GEOMETRY_SHADER, "shaders/skybox_layered.geom"};
    const ShaderSource cube_faces_geom{GL_GEOMETRY_SHADER, "shaders/cube_faces.geom"};
    const ShaderSource blur_frag{GL_FRAGMENT_SHADER, "shaders/reflection_blur.frag"};
    switch (id) {
        case ProgramId::ReflectionRadius: return Recipe{{fullscreen, blur_frag}, {"RADIUS"}};
        case ProgramId::ReflectionAverage: return Recipe{{fullscreen, blur_frag}, {"AVERAGE"}};
        case ProgramId::ReflectionDownsample: return Recipe{{fullscreen, blur_frag}, {"DOWNSAMPLE"}};
        case ProgramId::ReflectionBlur: return Recipe{{fullscreen, blur_frag}, {"BLUR"}};
        case ProgramId::DepthOnly: return Recipe{{mesh_vert, depth_frag}, {}};
        case ProgramId::DepthBackground: return Recipe{{mesh_vert, depth_frag}, {"BACKGROUND"}};
        case ProgramId::DepthFar: return Recipe{{mesh_vert, depth_frag}, {"FAR_DEPTH", "BACKGROUND"}};
        case ProgramId::Skybox: return Recipe{{fullscreen, skybox_frag}, {}};
        case ProgramId::SkyboxDisplayed: return Recipe{{fullscreen, skybox_frag}, {"DISPLAY_OUT"}};
        case ProgramId::SkyboxLayered: return Recipe{{fullscreen, skybox_geom, skybox_frag}, {"LAYERED"}};
        case ProgramId::Display: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/display.frag"}}, {}};
        case ProgramId::CubeConvert:
            return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/cube_convert.frag"}}, {}};
        case ProgramId::Prefilter:
            return Recipe{{fullscreen, cube_faces_geom, {GL_FRAGMENT_SHADER, "shaders/prefilter.frag"}}, {}};
        case ProgramId::CubeDownsample:
            return Recipe{{fullscreen, cube_faces_geom, {GL_FRAGMENT_SHADER, "shaders/cube_downsample.frag"}}, {}};
        case ProgramId::DebugLines:
            return Recipe{{{GL_VERTEX_SHADER, "shaders/debug_lines.vert"}, {GL_FRAGMENT_SHADER, "shaders/debug_lines.frag"}}, {}};
        case ProgramId::DebugColor:
            return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/debug_color.frag"}}, {}};
        case ProgramId::DepthAlphaTest: return Recipe{{mesh_vert, depth_frag}, {"ALPHA_TEST"}};
        case ProgramId::SsrPyramid: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_pyramid.frag"}}, {}};
        case ProgramId::SsrTrace: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_trace.frag"}}, {}};
        case ProgramId::SsrResolve: return Recipe{{fullscreen, {GL_FRAGMENT_SHADER, "shaders/ssr_resolve.frag"}}, {}};
        case ProgramId::Count: break;
    }
    return {};
}

// The defines of surface_feature's bits, in bit order.
constexpr const char* kFeatureDefines[surface_feature::kCount] = {
    "BASE_COLOR_MAP", "METALLIC_ROUGHNESS_MAP", "NORMAL_MAP", "EMISSIVE_MAP", "OCCLUSION_MAP",
    "ALPHA_MASK",     "CLEARCOAT",              "UNLIT",      "ENVIRONMENT_CUBE", "BOX_PROJECTION",
    "SPECULAR_MAPS",  "DISPLAY_OUT",            "VERTEX_COLOR", "FLAT_MATERIAL"};

}  // namespace

const gl::Program& Programs::get(ProgramId id, int clip_planes) {
    assert(id != ProgramId::Prefilter && "its sample count is compiled in: Programs::prefilter");
    assert(id != ProgramId::CubeDownsample && "its factor is compiled in: Programs::cubeDownsample");
    if (!drawsMeshes(id)) clip_planes = 0;
    auto& slot = programs_.at(static_cast<std::size_t>(id)).at(static_cast<std::size_t>(clip_planes));
    if (!slot) {
        Recipe r = recipe(id);
        if (drawsMeshes(id)) r.defines.push_back(clipPlanesDefine(clip_planes));
        slot.emplace(r.sources, r.defines);
    }
    return *slot;
}

const gl::Program& Programs::counted(ProgramId id, const char* define, int count) {
    if (auto it = counted_.find({id, count}); it != counted_.end()) return it->second;
    Recipe r = recipe(id);
    r.defines.push_back(std::string(define) + " " + std::to_string(count));
    return counted_.emplace(std::pair{id, count}, gl::Program(r.sources, r.defines)).first->second;
}

const gl::Program& Programs::display(int samples) {
    return samples <= 1 ? get(ProgramId::Display) : counted(ProgramId::Display, "SAMPLES", samples);
}

const gl::Program& Programs::prefilter(int sample_count) {
    assert(sample_count >= 1 && sample_count <= gpu::kMaxPrefilterSamples);
    return counted(ProgramId::Prefilter, "SAMPLE_COUNT", sample_count);
}

const gl::Program& Programs::cubeDownsample(int factor) {
    assert(factor >= 2 && (factor & (factor - 1)) == 0);
    return counted(ProgramId::CubeDownsample, "FACTOR", factor);
}

void Programs::setLights(const std::vector<Light>& lights) {
    light_count_ = std::min(static_cast<int>(lights.size()), gpu::kMaxLights);
    positional_lights_ = 0;
    for (int i = 0; i < light_count_; ++i)
        if (lights[static_cast<std::size_t>(i)].positional()) positional_lights_ |= 1u << i;
}

const gl::Program& Programs::surface(SurfaceKind kind, unsigned features, int clip_planes) {
    namespace f = surface_feature;
    features &= (1u << f::kCount) - 1;
    if (kind == SurfaceKind::Layered) clip_planes = 0;  // probe faces: no mirror planes
    assert(clip_planes >= 0 && clip_planes < static_cast<int>(kClipCounts));
    if (kind == SurfaceKind::MirrorSurface || kind == SurfaceKind::MirrorTexture)
        features &= ~(f::kAlphaMask | f::kClearcoat);
    // Only the camera's view and its own mirrors' surfaces write the displayed image.
    if (kind != SurfaceKind::Plain && kind != SurfaceKind::MirrorSurface) features &= ~f::kDisplayOut;
    const std::uint64_t key = features | static_cast<std::uint64_t>(kind) << f::kCount |
                              std::uint64_t{shadows_} << (f::kCount + 3) |
                              static_cast<std::uint64_t>(light_count_) << (f::kCount + 4) |
                              static_cast<std::uint64_t>(clip_planes) << (f::kCount + 8) |
                              static_cast<std::uint64_t>(positional_lights_) << (f::kCount + 12);
    if (auto it = surfaces_.find(key); it != surfaces_.end()) return it->second;
    const gl::ShaderSource mesh_vert{GL_VERTEX_SHADER, "shaders/mesh.vert"};
    const gl::ShaderSource mesh_frag{GL_FRAGMENT_SHADER, "shaders/mesh.frag"};
    std::vector<gl::ShaderSource> sources{mesh_vert, mesh_frag};
    std::vector<std::string> defines;
    switch (kind) {
        case SurfaceKind::Plain: break;
        case SurfaceKind::Layered:
            sources.insert(sources.begin() + 1, {GL_GEOMETRY_SHADER, "shaders/mesh_layered.geom"});
            defines.push_back("LAYERED");
            break;
        case SurfaceKind::MirrorSurface: defines.push_back("MIRROR_SURFACE"); break;
        case SurfaceKind::MirrorTexture: defines.push_back("MIRROR_TEXTURE"); break;
        case SurfaceKind::SsrGbuffer: defines.push_back("SSR_GBUFFER"); break;
    }
    for (int b = 0; b < f::kCount; ++b)
        if (features & (1u << b)) defines.push_back(kFeatureDefines[b]);
    if (shadows_) defines.push_back("SHADOWS");
    defines.push_back("LIGHT_COUNT " + std::to_string(light_count_));
    defines.push_back("LIGHT_POSITIONAL " + std::to_string(positional_lights_));
    defines.push_back(clipPlanesDefine(clip_planes));
    return surfaces_.emplace(key, gl::Program(sources, defines)).first->second;
}

}  // namespace speculum
