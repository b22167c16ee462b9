// Constants and the uniform block shared by C++ (src/render) and every shader. The library
// prepends this file to each shader after "#version"; C++ includes it directly.
#ifdef __cplusplus
#pragma once
#include <glm/glm.hpp>
namespace speculum::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#define SPECULUM_CONST inline constexpr int
#else
#define SPECULUM_CONST const int
#endif

SPECULUM_CONST kMaxLights = 8;
SPECULUM_CONST kMaxClipPlanes = 8;  // the minimum GL_MAX_CLIP_DISTANCES of GL 4.5
SPECULUM_CONST kViewBlockBinding = 0;
SPECULUM_CONST kBaseColorUnit = 0;
SPECULUM_CONST kMetallicRoughnessUnit = 1;
SPECULUM_CONST kEnvironmentUnit = 2;  // prefiltered radiance cube map (or a probe's)
SPECULUM_CONST kSourceUnit = 3;       // sources of conversion and prefiltering passes
SPECULUM_CONST kReflectionUnit = 5;   // a texture mirror's reflection, read by its surface
SPECULUM_CONST kReflectionDepthUnit = 6;    // its depth, read by the blur's radius pass
SPECULUM_CONST kReflectionAverageUnit = 7;  // its mean blur radius (uniform blur)
SPECULUM_CONST kNormalUnit = 4;       // tangent-space normal map (linear)
SPECULUM_CONST kEmissiveUnit = 8;     // emissive texture (sRGB)
SPECULUM_CONST kOcclusionUnit = 9;    // ambient occlusion texture (linear, R)
SPECULUM_CONST kClearcoatUnit = 10;          // KHR_materials_clearcoat's textures (linear):
SPECULUM_CONST kClearcoatRoughnessUnit = 11; // clearcoatTexture (R), clearcoatRoughnessTexture (G),
SPECULUM_CONST kClearcoatNormalUnit = 12;    // clearcoatNormalTexture
SPECULUM_CONST kSpecularUnit = 13;       // KHR_materials_specular's specularTexture (linear, A)
SPECULUM_CONST kSpecularColorUnit = 3;   // and its specularColorTexture (sRGB); shares kSourceUnit,
                                         // which only the conversion passes read
// A material's textures, as indices of mesh.frag's u_uv_transform and u_uv_set.
SPECULUM_CONST kBaseColorSlot = 0;
SPECULUM_CONST kMetallicRoughnessSlot = 1;
SPECULUM_CONST kNormalSlot = 2;
SPECULUM_CONST kEmissiveSlot = 3;
SPECULUM_CONST kOcclusionSlot = 4;
SPECULUM_CONST kClearcoatSlot = 5;
SPECULUM_CONST kClearcoatRoughnessSlot = 6;
SPECULUM_CONST kClearcoatNormalSlot = 7;
SPECULUM_CONST kSpecularSlot = 8;
SPECULUM_CONST kSpecularColorSlot = 9;
SPECULUM_CONST kTextureSlots = 10;
SPECULUM_CONST kShadowCubeUnit = 14;  // point lights' cube shadow maps (a cube map array)
SPECULUM_CONST kShadowUnit = 15;      // directional and spot lights' shadow maps (a 2D array)
SPECULUM_CONST kShadowBlockBinding = 1;
SPECULUM_CONST kMaxPrefilterSamples = 64;  // prefilter.frag's SAMPLE_COUNT

// One per view: the camera, or a reflection of it through a chain of mirrors. Geometry is drawn
// through V · R (the textbook's reflected modelview): R takes world space into the mirror world,
// where shading happens, so the lights given here are in mirror-world space too.
#ifdef __cplusplus
struct ViewBlock {
#else
layout(std140, binding = 0) uniform ViewBlock {
#endif
    mat4 view_projection;              // P · V (debug lines; meshes take P · V · R · M per draw)
    mat4 reflection;                   // R = R1 · R2 ··· Rk (identity for the camera's view)
    mat4 inverse_reflection;           // R⁻¹: mirror world back to world (environment lookups)
    mat4 sky_from_clip;                // clip-space (x, y, 1, 1) to a world-space view direction
    vec4 eye_position;                 // xyz: the real eye (the mirror world is seen from it)
    vec4 ambient;                      // rgb: ambient light
    vec4 clip_planes[kMaxClipPlanes];  // world space (before R), kept where dot(plane, x) >= 0
    vec4 light_position[kMaxLights];   // w = 1: point light position; w = 0: direction to it
    vec4 light_color[kMaxLights];      // rgb: colour × intensity
    vec4 light_spot[kMaxLights];       // xyz: where a spot light shines (unit); w: range (0: none)
    vec4 light_cone[kMaxLights];       // x, y: spot cone scale and offset (lightAttenuation)
    // How many lights and clip planes are in use is compiled into the programs (LIGHT_COUNT,
    // CLIP_PLANES; render/programs.hpp).
#ifdef __cplusplus
};
#else
} view_block;
#endif

// One per frame: how each light's shadow map is read (render/shadow_maps.hpp). Shadows are
// world-space facts, the same in every view: the mirror world looks them up at R⁻¹ · p.
#ifdef __cplusplus
struct ShadowBlock {
#else
layout(std140, binding = 1) uniform ShadowBlock {
#endif
    mat4 shadow_from_world[kMaxLights];  // directional and spot: world to the map's clip space
    vec4 shadow_map[kMaxLights];         // x: layer or cube index (−1: no shadow); y: 1 for a cube;
                                         // z: normal offset in world units, per unit of distance
                                         // from the light where w = 1 (perspective maps)
    vec4 shadow_light[kMaxLights];       // xyz: the light's position (spot and point lights)
    vec4 shadow_depth_range[kMaxLights]; // cube maps: x near, y far of the faces' projection
#ifdef __cplusplus
};
static_assert(sizeof(ShadowBlock) == kMaxLights * (64 + 3 * 16), "ShadowBlock must match std140");
static_assert(sizeof(ViewBlock) == 4 * 64 + 2 * 16 + (kMaxClipPlanes + 4 * kMaxLights) * 16,
              "ViewBlock must match the std140 layout of the GLSL block");
}  // namespace speculum::gpu
#else
} shadow_block;

// FLAT_MATERIAL (render/programs.hpp) with one or two lights: the view's eye and lights reach the
// fragments flat from mesh.vert too, decided here once for all three stages. 16 output vectors
// at most, within the 64 components GL 4.5 promises a vertex shader: a mirror's surface spends
// one on its blend (FLAT_MIRROR_BLEND), so it takes one light flat, not two.
#if defined(FLAT_MATERIAL) && (defined(MIRROR_SURFACE) || defined(MIRROR_TEXTURE))
#define FLAT_MIRROR_BLEND
#define FLAT_VIEW_MAX_LIGHTS 1
#else
#define FLAT_VIEW_MAX_LIGHTS 2
#endif
#if defined(FLAT_MATERIAL) && defined(LIGHT_COUNT)
#if LIGHT_COUNT >= 1 && LIGHT_COUNT <= FLAT_VIEW_MAX_LIGHTS
#define FLAT_VIEW
#endif
#endif

// KHR_lights_punctual's attenuation of a positional light at squared distance d2 whose direction
// to the surface makes cos_axis with the spot's axis: inverse square, windowed by the range as the
// extension recommends, clamp(1 − (d / range)⁴, 0, 1) / d², times the spot's smooth cone,
// clamp(cos_axis · scale + offset, 0, 1)² with scale = 1 / (cos inner − cos outer) and
// offset = −cos outer · scale (scale 0, offset 1 for a point light).
float lightAttenuation(float d2, float range, float cos_axis, vec2 cone) {
    float falloff = 1.0 / max(d2, 1e-4);
    if (range > 0.0) {
        float ratio2 = d2 / (range * range);
        falloff *= clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
    }
    float spot = clamp(cos_axis * cone.x + cone.y, 0.0, 1.0);
    return falloff * spot * spot;
}

// Display transform: Narkowicz's fit of the ACES filmic curve, then the sRGB transfer function.
// fromDisplay is its exact inverse, so that a colour given for display (unlit surfaces, the
// background, LDR sky images) becomes the radiance that displays as exactly that colour.
vec3 acesFit(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
vec3 srgbEncode(vec3 c) { return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c)); }
vec3 srgbDecode(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 toDisplay(vec3 radiance) { return srgbEncode(acesFit(max(radiance, vec3(0.0)))); }
vec3 fromDisplay(vec3 display) {
    vec3 y = srgbDecode(clamp(display, 0.0, 1.0));
    // Solve y·(2.43x² + 0.59x + 0.14) = 2.51x² + 0.03x for the positive root.
    vec3 a = 2.43 * y - 2.51, b = 0.59 * y - 0.03, c = 0.14 * y;
    return (-b - sqrt(max(b * b - 4.0 * a * c, 0.0))) / (2.0 * a);
}

// The direction through texel (s, t) of a cube face, from the OpenGL specification's face
// selection table (major axis and sc, tc) read backwards.
vec3 cubeFaceDirection(int face, vec2 st) {
    vec2 c = 2.0 * st - 1.0;  // (sc, tc)
    if (face == 0) return vec3(1.0, -c.y, -c.x);
    if (face == 1) return vec3(-1.0, -c.y, c.x);
    if (face == 2) return vec3(c.x, 1.0, c.y);
    if (face == 3) return vec3(c.x, -1.0, -c.y);
    if (face == 4) return vec3(c.x, -c.y, 1.0);
    return vec3(-c.x, -c.y, -1.0);
}
#endif
