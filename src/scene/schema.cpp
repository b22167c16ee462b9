// The tables behind speculum/schema.hpp: render switches and enum names, written once.
#include "speculum/schema.hpp"

namespace speculum::schema {
namespace {

constexpr EnumName<ClipMode> kClipModes[] = {
    {ClipMode::ClipDistance, "clip_distance", "clip distance"},
    {ClipMode::Oblique, "oblique", "oblique near plane"},
};
constexpr EnumName<ProbeMode> kProbeModes[] = {
    {ProbeMode::SixPass, "six_pass", "six passes"},
    {ProbeMode::Layered, "layered", "layered (one pass)"},
};
constexpr EnumName<DebugView> kDebugViews[] = {
    {DebugView::None, "none", "none"},
    {DebugView::StencilLevels, "stencil_levels", "stencil levels"},
    {DebugView::ReflectedFrusta, "reflected_frusta", "reflected frusta"},
    {DebugView::ReflectionTexture, "reflection_texture", "reflection texture"},
    {DebugView::BlurRadius, "blur_radius", "blur radius"},
    {DebugView::ReflectionSource, "reflection_source", "reflection source"},
};
constexpr EnumName<ProbeUpdate> kProbeUpdates[] = {
    {ProbeUpdate::EveryFrame, "every_frame", "every frame"},
    {ProbeUpdate::Once, "once", "once"},
    {ProbeUpdate::RoundRobin, "round_robin", "round robin (a face a frame)"},
};

constexpr EnumName<MirrorMethod> kMirrorMethods[] = {
    {MirrorMethod::Stencil, "stencil", "stencil"},
    {MirrorMethod::Texture, "texture", "texture"},
};
constexpr EnumName<MirrorBlur> kMirrorBlurs[] = {
    {MirrorBlur::Distance, "distance", "by distance to the plane"},
    {MirrorBlur::Uniform, "uniform", "uniform"},
};

constexpr EnumName<AlphaMode> kAlphaModes[] = {
    {AlphaMode::Opaque, "opaque", "opaque"},
    {AlphaMode::Mask, "mask", "mask (cut at alpha_cutoff)"},
    {AlphaMode::Blend, "blend", "blend"},
};

constexpr IntValue kMsaaSamples[] = {{1, "off"}, {2, "2x"}, {4, "4x"}, {8, "8x"}};
constexpr IntValue kShadowMapSizes[] = {{512, "512"}, {1024, "1024"}, {2048, "2048"}, {4096, "4096"}};

using R = RenderOptions;
using K = SwitchKind;

// The docs' order, which is also the order the loader lists known keys in.
const RenderSwitch kRenderSwitches[] = {
    {.key = "reflections", .label = "reflections",
     .description = "master switch for every reflection",
     .kind = K::Bool, .field = &R::reflections},
    {.key = "stencil", .label = "stencil",
     .description = "keep each reflection inside its mirror",
     .kind = K::Bool, .field = &R::stencil},
    {.key = "clip_plane", .label = "clip plane",
     .description = "drop what lies behind the mirror",
     .kind = K::Bool, .field = &R::clip_plane},
    {.key = "flip_winding", .label = "flip winding",
     .description = "reflection reverses handedness: flip the front face",
     .kind = K::Bool, .field = &R::flip_winding},
    {.key = "blend", .label = "blend",
     .description = "draw the mirror surface over its reflection",
     .kind = K::Bool, .field = &R::blend},
    {.key = "reflect_lights", .label = "reflect lights",
     .description = "light the mirror world with mirrored lights",
     .kind = K::Bool, .field = &R::reflect_lights},
    {.key = "cull", .label = "cull",
     .description = "skip what a view cannot see: objects and mesh clusters outside its frustum (a reflection's through its mirror's screen bounds), clusters facing away",
     .kind = K::Bool, .field = &R::cull},
    {.key = "scissor", .label = "scissor",
     .description = "scissor each reflection pass to its mirror's screen rectangle",
     .kind = K::Bool, .field = &R::scissor},
    {.key = "clip_mode", .label = "clip mode",
     .description = "how clip_plane clips: gl_ClipDistance or an oblique near plane",
     .kind = K::Enum, .field = &R::clip_mode},
    {.key = "max_depth", .label = "max depth",
     .description = "mirrors seen in mirrors, levels of reflection",
     .kind = K::IntRange, .field = &R::max_depth, .min = 0, .max = 8},
    {.key = "reflection_lod", .label = "reflection lod",
     .description = "share of each mesh's triangles drawn where it is seen only in reflection (mirror levels, probe faces); 1: all",
     .kind = K::FloatRange, .field = &R::reflection_lod, .fmin = 0.0f, .fmax = 1.0f, .min_exclusive = true},
    {.key = "msaa", .label = "msaa",
     .description = "samples per pixel; 1 is off",
     .kind = K::IntChoice, .field = &R::msaa, .int_values = kMsaaSamples, .unit = "samples per pixel"},
    {.key = "probes", .label = "probes",
     .description = "render dynamic probes (off: objects reflect the environment)",
     .kind = K::Bool, .field = &R::probes},
    {.key = "probe_mode", .label = "probe mode",
     .description = "six passes a probe, or one layered pass",
     .kind = K::Enum, .field = &R::probe_mode},
    {.key = "fresnel", .label = "fresnel (environment)",
     .description = "Schlick Fresnel on environment reflections (off: F0 alone)",
     .kind = K::Bool, .field = &R::fresnel},
    {.key = "shadows", .label = "shadows",
     .description = "shadow maps for every light that casts shadows",
     .kind = K::Bool, .field = &R::shadows},
    {.key = "shadow_map_size", .label = "shadow map size",
     .description = "texels square of a 2D shadow map; a point light's cube faces are half as wide",
     .kind = K::IntChoice, .field = &R::shadow_map_size, .int_values = kShadowMapSizes, .unit = "texels"},
    {.key = "ssr", .label = "ssr",
     .description = "screen-space reflections on the camera's view (Hi-Z traced, probe or environment as fallback)",
     .kind = K::Bool, .field = &R::ssr},
    {.key = "ssr_max_roughness", .label = "ssr max roughness",
     .description = "surfaces rougher than this keep the probe or environment alone",
     .kind = K::FloatRange, .field = &R::ssr_max_roughness, .fmin = 0.0f, .fmax = 1.0f},
    {.key = "ssr_thickness", .label = "ssr thickness",
     .description = "world units a depth-buffer surface is assumed thick (hits deeper behind it are misses)",
     .kind = K::FloatRange, .field = &R::ssr_thickness, .fmin = 0.0f, .fmax = 100.0f, .min_exclusive = true},
    {.key = "ssr_max_steps", .label = "ssr max steps",
     .description = "depth lookups a ray may take: half in its Hi-Z traversal, the rest marching on",
     .kind = K::IntRange, .field = &R::ssr_max_steps, .min = 1, .max = 256},
    {.key = "ssr_half_resolution", .label = "ssr half resolution",
     .description = "trace one ray per 2x2 pixels, which the four share (about a quarter of the trace)",
     .kind = K::Bool, .field = &R::ssr_half_resolution},
    {.key = "debug_view", .label = "debug view",
     .description = "an overlay: stencil levels, reflected frusta, reflection textures, blur radii or reflection sources",
     .kind = K::Enum, .field = &R::debug_view},
};

}  // namespace

const EnumSchema<ClipMode>& enumSchema(ClipMode) {
    static const EnumSchema<ClipMode> schema{"clip mode", kClipModes};
    return schema;
}
const EnumSchema<ProbeMode>& enumSchema(ProbeMode) {
    static const EnumSchema<ProbeMode> schema{"probe mode", kProbeModes};
    return schema;
}
const EnumSchema<DebugView>& enumSchema(DebugView) {
    static const EnumSchema<DebugView> schema{"debug view", kDebugViews};
    return schema;
}
const EnumSchema<ProbeUpdate>& enumSchema(ProbeUpdate) {
    static const EnumSchema<ProbeUpdate> schema{"update mode", kProbeUpdates};
    return schema;
}

const EnumSchema<MirrorMethod>& enumSchema(MirrorMethod) {
    static const EnumSchema<MirrorMethod> schema{"mirror method", kMirrorMethods};
    return schema;
}
const EnumSchema<MirrorBlur>& enumSchema(MirrorBlur) {
    static const EnumSchema<MirrorBlur> schema{"blur", kMirrorBlurs};
    return schema;
}

const EnumSchema<AlphaMode>& enumSchema(AlphaMode) {
    static const EnumSchema<AlphaMode> schema{"alpha mode", kAlphaModes};
    return schema;
}

std::span<const RenderSwitch> renderSwitches() { return kRenderSwitches; }

std::string allowedValues(const RenderSwitch& s) {
    std::string out;
    for (std::size_t i = 0; i < s.int_values.size(); ++i) {
        if (i > 0) out += i + 1 == s.int_values.size() ? " or " : ", ";
        out += std::to_string(s.int_values[i].value);
    }
    return out + " " + std::string(s.unit);
}

const RenderSwitch* findRenderSwitch(std::string_view key) {
    for (const RenderSwitch& s : kRenderSwitches)
        if (s.key == key) return &s;
    return nullptr;
}

}  // namespace speculum::schema
