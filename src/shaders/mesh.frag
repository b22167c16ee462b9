// Surfaces: glTF metallic-roughness under point and directional lights (GGX, Smith, Schlick)
// and the environment (a prefiltered radiance cube: the scene's, or the object's own probe),
// or unlit. With MIRROR_SURFACE, the mirror's own surface laid over its reflection through
// dual-source blending: result = surface · (1 − F) + reflection · F · tint.
// With MIRROR_TEXTURE, the same blend with the reflection read from the mirror's own texture.
// Every variant writes radiance: the display transform comes once, at the end (display.frag).
// With CLEARCOAT, KHR_materials_clearcoat's layer over the base: a variant of its own, drawn for
// coated parts only, since llvmpipe pays for the layer's code on every fragment even where a
// uniform switches it off (the default scene measured 30 % slower).
// With SHADOWS, the shadow maps' lookups (render/shadow_maps.hpp): a variant for the same
// reason, only while render.shadows is on (the lookups cost the default scene 1.7x its scene pass
// when merely skipped by a uniform).
// The material's maps, MASK's discard, unlit shading and the environment's kind are variants too
// (render/programs.hpp surface_feature), for the same reason: BASE_COLOR_MAP,
// METALLIC_ROUGHNESS_MAP, NORMAL_MAP, EMISSIVE_MAP, OCCLUSION_MAP, ALPHA_MASK, UNLIT,
// ENVIRONMENT_CUBE, BOX_PROJECTION, VERTEX_COLOR.
// LIGHT_COUNT: the scene's lights (at most kMaxLights), compiled in so that the light loop unrolls,
// and LIGHT_POSITIONAL, a bit per light set for point and spot lights, so that each unrolled light
// runs only its own kind's code (llvmpipe runs both sides of a branch on a uniform), as three.js
// compiles its light counts by kind into its programs.
// With DISPLAY_OUT, the display transform's tone curve applied here (Output::DisplayedImage,
// render/programs.hpp): the camera's view writes the displayed image itself, and with
// MIRROR_SURFACE its mirrors' surfaces too, blending over the reflection read from its target.
// With SSR_GBUFFER (the camera's own scene pass while render.ssr is on), three more outputs for
// the screen-space reflections' resolve (render/ssr_pass.hpp): the normal and roughness, the
// environment reflection's weight F_env with the source that answered, and that reflection.
// Variants: LIGHT_COUNT=1 LIGHT_POSITIONAL=0 | FLAT_MATERIAL LIGHT_COUNT=1 LIGHT_POSITIONAL=0 | FLAT_MATERIAL LAYERED DISPLAY_OUT MIRROR_SURFACE LIGHT_COUNT=2 LIGHT_POSITIONAL=1 | FLAT_MATERIAL LAYERED CLEARCOAT SHADOWS LIGHT_COUNT=1 LIGHT_POSITIONAL=1 | FLAT_MATERIAL MIRROR_TEXTURE LIGHT_COUNT=3 LIGHT_POSITIONAL=2 | FLAT_MATERIAL MIRROR_SURFACE DISPLAY_OUT LIGHT_COUNT=1 LIGHT_POSITIONAL=0 | FLAT_MATERIAL MIRROR_SURFACE LAYERED LIGHT_COUNT=1 LIGHT_POSITIONAL=1 | FLAT_MATERIAL MIRROR_TEXTURE LIGHT_COUNT=1 LIGHT_POSITIONAL=0 | FLAT_MATERIAL SSR_GBUFFER UNLIT ALPHA_MASK LIGHT_COUNT=1 LIGHT_POSITIONAL=0 | MIRROR_SURFACE FAR_DEPTH LAYERED LIGHT_COUNT=0 LIGHT_POSITIONAL=1 | MIRROR_TEXTURE LIGHT_COUNT=2 LIGHT_POSITIONAL=3 | CLEARCOAT LIGHT_COUNT=8 LIGHT_POSITIONAL=255 | CLEARCOAT LAYERED LIGHT_COUNT=3 LIGHT_POSITIONAL=5 | SHADOWS LIGHT_COUNT=1 LIGHT_POSITIONAL=2 | SHADOWS MIRROR_SURFACE LAYERED LIGHT_COUNT=0 LIGHT_POSITIONAL=0 | SHADOWS MIRROR_TEXTURE LIGHT_COUNT=2 LIGHT_POSITIONAL=1 | SHADOWS CLEARCOAT LIGHT_COUNT=8 LIGHT_POSITIONAL=3 | SHADOWS CLEARCOAT LAYERED LIGHT_COUNT=3 VERTEX_COLOR LIGHT_POSITIONAL=255 | UNLIT LIGHT_COUNT=1 LIGHT_POSITIONAL=5 | BASE_COLOR_MAP METALLIC_ROUGHNESS_MAP NORMAL_MAP EMISSIVE_MAP OCCLUSION_MAP ALPHA_MASK ENVIRONMENT_CUBE BOX_PROJECTION LIGHT_COUNT=0 VERTEX_COLOR LIGHT_POSITIONAL=2 | BASE_COLOR_MAP METALLIC_ROUGHNESS_MAP NORMAL_MAP EMISSIVE_MAP OCCLUSION_MAP ENVIRONMENT_CUBE BOX_PROJECTION SHADOWS CLEARCOAT LAYERED LIGHT_COUNT=2 LIGHT_POSITIONAL=0 | BASE_COLOR_MAP NORMAL_MAP ENVIRONMENT_CUBE SHADOWS MIRROR_TEXTURE LIGHT_COUNT=8 LIGHT_POSITIONAL=1 | BASE_COLOR_MAP NORMAL_MAP ENVIRONMENT_CUBE SHADOWS MIRROR_SURFACE LIGHT_COUNT=3 LIGHT_POSITIONAL=3 | BASE_COLOR_MAP UNLIT ALPHA_MASK LIGHT_COUNT=1 LIGHT_POSITIONAL=255 | SSR_GBUFFER LIGHT_COUNT=0 LIGHT_POSITIONAL=5 | SSR_GBUFFER CLEARCOAT SHADOWS LIGHT_COUNT=2 LIGHT_POSITIONAL=2 | SSR_GBUFFER UNLIT LIGHT_COUNT=8 LIGHT_POSITIONAL=0 | SSR_GBUFFER ENVIRONMENT_CUBE BASE_COLOR_MAP OCCLUSION_MAP LIGHT_COUNT=3 LIGHT_POSITIONAL=1 | SPECULAR_MAPS LIGHT_COUNT=1 LIGHT_POSITIONAL=3 | SPECULAR_MAPS CLEARCOAT SHADOWS ENVIRONMENT_CUBE LIGHT_COUNT=0 LIGHT_POSITIONAL=255 | DISPLAY_OUT LIGHT_COUNT=2 LIGHT_POSITIONAL=5 | DISPLAY_OUT MIRROR_SURFACE SHADOWS BASE_COLOR_MAP LIGHT_COUNT=8 VERTEX_COLOR LIGHT_POSITIONAL=2 | DISPLAY_OUT BASE_COLOR_MAP NORMAL_MAP ENVIRONMENT_CUBE SHADOWS CLEARCOAT LIGHT_COUNT=3 LIGHT_POSITIONAL=0 | DISPLAY_OUT UNLIT ALPHA_MASK LIGHT_COUNT=1 LIGHT_POSITIONAL=1
#if !defined(LIGHT_COUNT) || !defined(LIGHT_POSITIONAL)
#error "LIGHT_COUNT, LIGHT_POSITIONAL: the scene's lights, defined by render/programs.cpp"
#endif
#ifdef LAYERED
in vec3 g_position;
in vec3 g_normal;
in vec2 g_uv;
in vec4 g_tangent;
in vec2 g_uv1;
in vec4 g_color;
#define v_uv1 g_uv1
#define v_color g_color
#define v_position g_position
#define v_normal g_normal
#define v_uv g_uv
#define v_tangent g_tangent
#else
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;
in vec2 v_uv1;
in vec4 v_color;
#endif

// Each texture's coordinate set (0: v_uv, 1: v_uv1) and KHR_texture_transform, by slot
// (kBaseColorSlot ...).
uniform mat3 u_uv_transform[kTextureSlots];
// material.uv_scale, applied in mesh.vert before the transforms: in the last column of the
// draw's matrices there (mesh.vert's u_object, the same uniform in both stages).
uniform mat4 u_object[4];
#define u_uv_scale u_object[3][3].xy
uniform int u_uv_set[kTextureSlots];
vec2 textureUv(int slot) {
    vec2 uv = u_uv_set[slot] == 1 ? v_uv1 : v_uv;
    return (u_uv_transform[slot] * vec3(uv, 1.0)).xy;
}

// The material's constants, and the environment's that every fragment reads: with FLAT_MATERIAL
// (render/programs.hpp surface_feature::kFlatMaterial) flat inputs from mesh.vert, which reads
// the uniforms per vertex; else the uniforms themselves. The same names either way.
#ifdef FLAT_MATERIAL
#ifdef LAYERED
flat in vec4 g_base, g_emission, g_dielectric, g_env, g_switches;
#define material_base g_base
#define material_emission g_emission
#define material_dielectric g_dielectric
#define material_env g_env
#define material_switches g_switches
#else
flat in vec4 v_base, v_emission, v_dielectric, v_env, v_switches;
#define material_base v_base
#define material_emission v_emission
#define material_dielectric v_dielectric
#define material_env v_env
#define material_switches v_switches
#endif
#else
uniform vec3 u_color;
uniform float u_alpha;           // baseColorFactor's alpha
uniform vec3 u_emissive;
uniform float u_metallic;
uniform vec3 u_dielectric_f0;    // Material::dielectricF0(): KHR_materials_ior and _specular
uniform float u_dielectric_f90;  // Material::dielectricF90()
uniform vec3 u_env_radiance;     // a uniform environment's radiance
uniform float u_roughness;
uniform int u_alpha_mode;        // 0 OPAQUE, 1 MASK, 2 BLEND (glTF 2.0 §3.9.4)
uniform int u_env_specular;      // 0: no environment reflection (render.reflections off)
uniform int u_env_fresnel;       // render.fresnel
#define material_base vec4(u_color, u_alpha)
#define material_emission vec4(u_emissive, u_metallic)
#define material_dielectric vec4(u_dielectric_f0, u_dielectric_f90)
#define material_env vec4(u_env_radiance, u_roughness)
#define material_switches vec4(float(u_alpha_mode), float(u_env_specular), float(u_env_fresnel), 0.0)
#endif
#ifdef FLAT_VIEW
#ifdef LAYERED
flat in vec4 g_eye;
flat in vec4 g_light_position[LIGHT_COUNT];
flat in vec4 g_light_color[LIGHT_COUNT];
#define view_eye g_eye
#define view_light_position g_light_position
#define view_light_color g_light_color
#else
flat in vec4 v_eye;
flat in vec4 v_light_position[LIGHT_COUNT];
flat in vec4 v_light_color[LIGHT_COUNT];
#define view_eye v_eye
#define view_light_position v_light_position
#define view_light_color v_light_color
#endif
#else
#define view_eye view_block.eye_position
#define view_light_position view_block.light_position
#define view_light_color view_block.light_color
#endif
#ifdef SPECULAR_MAPS
// KHR_materials_specular's textures: 1 specularTexture (A scales u_specular), 2
// specularColorTexture (RGB, sRGB-decoded, scales u_specular_color).
uniform int u_specular_maps;
uniform float u_ior_f0;  // Material::iorF0(): ((ior − 1) / (ior + 1))²
uniform float u_specular;
uniform vec3 u_specular_color;
layout(binding = 13) uniform sampler2D u_specular_texture;        // kSpecularUnit
layout(binding = 3) uniform sampler2D u_specular_color_texture;   // kSpecularColorUnit
#endif
#ifdef CLEARCOAT
uniform float u_clearcoat;             // KHR_materials_clearcoat
uniform float u_clearcoat_roughness;
// Which of its textures the material has: 1 clearcoatTexture, 2 clearcoatRoughnessTexture,
// 4 clearcoatNormalTexture (a uniform, not variants: coated materials are few).
uniform int u_clearcoat_maps;
uniform float u_clearcoat_normal_scale;
layout(binding = 10) uniform sampler2D u_clearcoat_texture;            // kClearcoatUnit, R
layout(binding = 11) uniform sampler2D u_clearcoat_roughness_texture;  // kClearcoatRoughnessUnit, G
layout(binding = 12) uniform sampler2D u_clearcoat_normal_texture;     // kClearcoatNormalUnit
#endif
uniform float u_alpha_cutoff;
#ifdef BASE_COLOR_MAP
layout(binding = 0) uniform sampler2D u_base_color_texture;  // kBaseColorUnit, sRGB
#endif
#ifdef METALLIC_ROUGHNESS_MAP
layout(binding = 1) uniform sampler2D u_metallic_roughness_texture;
#endif
#ifdef NORMAL_MAP
uniform float u_normal_scale;     // glTF normalTexture.scale
uniform vec2 u_normal_offset;     // added to v_uv for the normal map (animate.normal_scroll)
layout(binding = 4) uniform sampler2D u_normal_texture;  // kNormalUnit, linear
#endif
#ifdef EMISSIVE_MAP
layout(binding = 8) uniform sampler2D u_emissive_texture;   // kEmissiveUnit, sRGB
#endif
#ifdef OCCLUSION_MAP
uniform float u_occlusion_strength;  // glTF occlusionTexture.strength
layout(binding = 9) uniform sampler2D u_occlusion_texture;  // kOcclusionUnit, linear, R
#endif

// The shading normal from the tangent-space normal map (glTF 2.0 §3.9.3): the texel's
// (2c − 1), X and Y scaled by u_normal_scale, in the frame (t, b, n), b = cross(n, t) · w.
// `n`: the unit interpolated normal of the front face. `slot`: the map's texture slot, whose
// KHR_texture_transform turns and scales the coordinates and so the frame the map is drawn in.
vec3 tangentFrameNormal(vec3 n, vec3 texel, float scale, int slot) {
    vec3 t = v_tangent.xyz - n * dot(n, v_tangent.xyz);  // Gram-Schmidt after interpolation
    if (dot(t, t) < 1e-12) return n;
    t = normalize(t);
    float w = v_tangent.w < 0.0 ? -1.0 : 1.0;
    vec3 b = cross(n, t) * w;
    // The transformed u' = L·(u, v) + offset (L: the transform after uv_scale) runs along
    // ∂P/∂u' = ∂P/∂u·∂u/∂u' + ∂P/∂v·∂v/∂u', L⁻¹'s first column; ∂P/∂u is along t and ∂P/∂v
    // along −b (glTF's green points to −v). The bitangent follows MikkTSpace's rule,
    // b' = cross(n, t')·w, its sign flipped where L mirrors. Exact for turns and uniform or
    // mirroring scales; under a non-uniform one the frame stays orthonormal, as MikkTSpace's does.
    mat2 uv_linear = mat2(u_uv_transform[slot]) * mat2(u_uv_scale.x, 0.0, 0.0, u_uv_scale.y);
    float det = determinant(uv_linear);
    if (abs(det) > 1e-12) {
        vec2 du = vec2(uv_linear[1][1], -uv_linear[0][1]) / det;  // L⁻¹'s first column: adj(L)/det
        t = normalize(du.x * t - du.y * b);  // t and b are orthonormal: never zero
        b = cross(n, t) * w * sign(det);
    }
    vec3 m = texel * 2.0 - 1.0;
    m.xy *= scale;
    vec3 mapped = mat3(t, b, n) * m;
    return dot(mapped, mapped) > 1e-12 ? normalize(mapped) : n;
}
vec3 normalMapped(vec3 n) {
#ifndef NORMAL_MAP
    return n;
#else
    return tangentFrameNormal(n, texture(u_normal_texture, textureUv(kNormalSlot) + u_normal_offset).rgb, u_normal_scale,
                              kNormalSlot);
#endif
}

#ifdef CLEARCOAT
// The coat's strength, roughness and normal (of the front face) where the fragment lies: the
// factors times their textures' R and G, and the coat's own normal map or else the surface's
// normal without the base's map.
struct Coat {
    float factor, roughness;
    vec3 normal;
};
Coat coatHere() {
    Coat c = Coat(u_clearcoat, u_clearcoat_roughness, normalize(v_normal));
    if ((u_clearcoat_maps & 1) != 0) c.factor *= texture(u_clearcoat_texture, textureUv(kClearcoatSlot)).r;
    if ((u_clearcoat_maps & 2) != 0)
        c.roughness *= texture(u_clearcoat_roughness_texture, textureUv(kClearcoatRoughnessSlot)).g;
    if ((u_clearcoat_maps & 4) != 0)
        c.normal = tangentFrameNormal(c.normal, texture(u_clearcoat_normal_texture, textureUv(kClearcoatNormalSlot)).rgb,
                                      u_clearcoat_normal_scale, kClearcoatNormalSlot);
    c.roughness = clamp(c.roughness, 0.0, 1.0);
    return c;
}
#endif

// The environment this object reflects.
#ifdef ENVIRONMENT_CUBE
layout(binding = 2) uniform samplerCube u_environment;  // kEnvironmentUnit
#endif
uniform float u_env_max_lod;        // roughness 1 → the last prefiltered level
#ifdef BOX_PROJECTION
uniform vec3 u_box_min;             // Lagarde: parallax-corrected lookups against a box
uniform vec3 u_box_max;
uniform vec3 u_probe_position;
#endif

// A mirror's blend over its reflection: the tint and reflectivity, and whether Schlick's Fresnel
// scales the reflectivity; flat from mesh.vert with FLAT_MIRROR_BLEND (common.glsl), as the
// material's constants are.
#ifdef FLAT_MIRROR_BLEND
#ifdef LAYERED
flat in vec4 g_mirror_blend;
#define mirror_blend g_mirror_blend
#else
flat in vec4 v_mirror_blend;
#define mirror_blend v_mirror_blend
#endif
#define mirror_fresnel (material_switches.w != 0.0)
#elif defined(MIRROR_SURFACE) || defined(MIRROR_TEXTURE)
uniform float u_reflectivity;
uniform vec3 u_tint;
uniform int u_fresnel;
#define mirror_blend vec4(u_tint, u_reflectivity)
#define mirror_fresnel (u_fresnel != 0)
#endif
#if defined(MIRROR_SURFACE) && defined(DISPLAY_OUT)
// The camera's mirror surfaces into the displayed image (Output::DisplayedImage): the blend is
// done here, over the reflection's radiance at this pixel.
layout(binding = 5) uniform sampler2D u_reflected_radiance;  // kReflectionUnit
layout(location = 0) out vec4 o_color;
#elif defined(MIRROR_SURFACE)
layout(location = 0, index = 0) out vec4 o_color;
layout(location = 0, index = 1) out vec4 o_reflection_weight;
#else
layout(location = 0) out vec4 o_color;
#endif
#ifdef SSR_GBUFFER
layout(location = 1) out vec4 o_ssr_normal;    // world normal, roughness
layout(location = 2) out vec4 o_ssr_weight;    // F_env · ao (what the environment reflection was weighted by), source
layout(location = 3) out vec4 o_ssr_fallback;  // the environment reflection's radiance (probe or environment)
uniform int u_env_is_probe;                    // the object's environment is its own probe
vec3 ssr_f_env = vec3(0.0), ssr_fallback = vec3(0.0);
float ssr_roughness = 1.0;
#endif
#ifdef MIRROR_TEXTURE
// The reflection drawn into a texture (render/reflection_texture.hpp), covering this view's
// pixels u_reflection_rect (x0, y0, width, height), in the first u_reflection_extent of it.
layout(binding = 5) uniform sampler2D u_reflection;        // kReflectionUnit: radiance
layout(binding = 6) uniform sampler2D u_reflection_depth;  // kReflectionDepthUnit
uniform vec4 u_reflection_rect;
uniform vec2 u_reflection_extent;
// Bending: the ray reflected about the normal map's normal, its tilt scaled by u_distortion,
// followed as far as the unbent ray went (first order), then projected into the texture.
uniform float u_distortion;
uniform mat4 u_reflection_from_surface;  // this view's mirror-world space to the texture's clip space
uniform mat4 u_surface_from_reflection;  // its inverse
uniform int u_reflection_debug;          // 1: the reflection texture alone; 2: its blur radius
uniform int u_reflection_blurred;        // its alpha holds blur radii (else no blur: radius 0)

// Blur radius 0 → 48 texels as black, blue, green, yellow, white.
vec3 radiusColor(float radius) {
    float t = clamp(radius / 48.0, 0.0, 1.0) * 4.0;
    const vec3 ramp[5] = vec3[5](vec3(0.0), vec3(0.1, 0.2, 1.0), vec3(0.1, 0.9, 0.2), vec3(1.0, 0.9, 0.1), vec3(1.0));
    int i = min(int(t), 3);
    return mix(ramp[i], ramp[i + 1], t - float(i));
}

vec2 reflectionLookup(vec3 n_geometric, vec3 n_mapped, vec3 v) {
    vec2 uv = (gl_FragCoord.xy - u_reflection_rect.xy) / u_reflection_rect.zw;
    if (u_distortion > 0.0) {
        float depth = textureLod(u_reflection_depth, uv * u_reflection_extent, 0.0).r;
        vec3 bent = reflect(-v, normalize(n_geometric + u_distortion * (n_mapped - n_geometric)));
        vec4 clip;
        if (depth < 1.0) {
            vec4 hit = u_surface_from_reflection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
            float distance = length(hit.xyz / hit.w - v_position);
            clip = u_reflection_from_surface * vec4(v_position + bent * distance, 1.0);
        } else {
            clip = u_reflection_from_surface * vec4(bent, 0.0);  // the sky: a direction
        }
        if (clip.w > 0.0) uv = clip.xy / clip.w * 0.5 + 0.5;
    }
    // The guard band keeps bent lookups inside; past it the edge texel is the best guess.
    return clamp(uv, vec2(0.0), vec2(1.0)) * u_reflection_extent;
}
#endif

const float kPi = 3.14159265358979;

// Trowbridge-Reitz / GGX normal distribution, alpha = roughness² (Karis 2013).
float distributionGgx(float n_dot_h, float alpha) {
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith-Schlick geometry term with k = (roughness + 1)² / 8 for analytic lights (Karis 2013).
float geometrySmith(float n_dot_v, float n_dot_l, float roughness) {
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    return (n_dot_v / (n_dot_v * (1.0 - k) + k)) * (n_dot_l / (n_dot_l * (1.0 - k) + k));
}

// x⁵ by multiplication: pow() is exp2(5·log2 x), two polynomial approximations on llvmpipe.
float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

vec3 fresnelSchlick(vec3 f0, float cos_theta) {
    return f0 + (1.0 - f0) * pow5(1.0 - clamp(cos_theta, 0.0, 1.0));
}

// Schlick with a reflectance F90 at grazing angles (KHR_materials_specular).
vec3 fresnelSchlick(vec3 f0, vec3 f90, float cos_theta) {
    return f0 + (f90 - f0) * pow5(1.0 - clamp(cos_theta, 0.0, 1.0));
}

// Lagarde and Zanuttini 2012: intersect the ray from the shaded point with the proxy box (from
// inside) and look up the direction from the probe to that hit point.
#ifdef BOX_PROJECTION
vec3 boxProjected(vec3 position, vec3 direction) {
    vec3 to_max = (u_box_max - position) / direction;
    vec3 to_min = (u_box_min - position) / direction;
    vec3 far_side = max(to_max, to_min);
    float t = min(min(far_side.x, far_side.y), far_side.z);
    return position + direction * t - u_probe_position;
}
#endif

vec3 environment(vec3 direction, float lod) {
#ifdef ENVIRONMENT_CUBE
    return textureLod(u_environment, direction, lod).rgb;
#else
    return material_env.rgb;
#endif
}

// Light i as it arrives at this fragment: the unit direction `l` towards it (mirror world) and
// its attenuation (1 for directional lights; KHR_lights_punctual's for point and spot lights).
float lightArriving(int i, out vec3 l) {
    vec4 lp = view_light_position[i];
    if (((LIGHT_POSITIONAL >> i) & 1) == 0) {  // directional: a constant once the loop unrolls
        l = lp.xyz;
        return 1.0;
    }
    vec3 to_light = lp.xyz - v_position;
    float d2 = dot(to_light, to_light);
    l = to_light * inversesqrt(max(d2, 1e-12));
    vec4 spot = view_block.light_spot[i];
    return lightAttenuation(d2, spot.w, dot(-l, spot.xyz), view_block.light_cone[i].xy);
}

#ifdef SHADOWS
// Shadow maps (render/shadow_maps.hpp), bound only while render.shadows is on.
layout(binding = 15) uniform sampler2DArrayShadow u_shadow_maps;  // kShadowUnit
layout(binding = 14) uniform samplerCubeArrayShadow u_shadow_cubes;  // kShadowCubeUnit

// The share of light i that reaches world-space point p with world normal n: 1 unshadowed.
// The point is first pushed along its normal by a texel and a half of the map (normal-offset
// shadows, Holbert 2011), which with the casters' slope-scaled depth bias keeps a lit surface
// from shadowing itself at grazing light. Four bilinear comparisons half a texel apart filter
// over 3 × 3 texels (percentage-closer filtering, Reeves et al. 1987).
float shadowVisibility(int i, vec3 p, vec3 n) {
    vec4 map = shadow_block.shadow_map[i];
    if (map.x < 0.0) return 1.0;
    vec3 light = shadow_block.shadow_light[i].xyz;
    float offset = map.w > 0.5 ? map.z * length(p - light) : map.z;
    p += n * offset;
    if (map.y > 0.5) {
        // The face's depth of p: its major axis z, through the faces' projection to [0, 1].
        vec3 d = p - light;
        float z = max(max(abs(d.x), abs(d.y)), abs(d.z));
        float near = shadow_block.shadow_depth_range[i].x, far = shadow_block.shadow_depth_range[i].y;
        float depth = 0.5 * ((far + near) / (far - near) - 2.0 * far * near / ((far - near) * z)) + 0.5;
        return texture(u_shadow_cubes, vec4(d, map.x), depth);
    }
    vec4 clip = shadow_block.shadow_from_world[i] * vec4(p, 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 c = clip.xyz / clip.w * 0.5 + 0.5;
    // Outside the map's frustum nothing was drawn that could shadow it.
    if (any(lessThan(c, vec3(0.0))) || any(greaterThan(c, vec3(1.0)))) return 1.0;
    vec2 texel = 0.5 / vec2(textureSize(u_shadow_maps, 0).xy);
    return 0.25 * (texture(u_shadow_maps, vec4(c.xy + vec2(-texel.x, -texel.y), map.x, c.z)) +
                   texture(u_shadow_maps, vec4(c.xy + vec2(texel.x, -texel.y), map.x, c.z)) +
                   texture(u_shadow_maps, vec4(c.xy + vec2(-texel.x, texel.y), map.x, c.z)) +
                   texture(u_shadow_maps, vec4(c.xy + vec2(texel.x, texel.y), map.x, c.z)));
}
#endif

// `ao`: the occlusion map's factor, which darkens the environment's light only (glTF 2.0
// §3.9.4: "areas that receive less indirect lighting"); the lights stay direct.
// A dielectric's F0 and F90 here: Material::dielectricF0() and dielectricF90() with the
// extension's textures, F0 = min(f0_ior · specularColor, 1) · specular, F90 = specular.
void dielectricFresnel(out vec3 f0, out float f90) {
    f0 = material_dielectric.rgb;
    f90 = material_dielectric.a;
#ifdef SPECULAR_MAPS
    float specular = u_specular;
    vec3 color = u_specular_color;
    if ((u_specular_maps & 1) != 0) specular *= texture(u_specular_texture, textureUv(kSpecularSlot)).a;
    if ((u_specular_maps & 2) != 0) color *= texture(u_specular_color_texture, textureUv(kSpecularColorSlot)).rgb;
    f0 = min(vec3(u_ior_f0) * color, vec3(1.0)) * specular;
    f90 = specular;
#endif
}

vec3 shade(vec3 n, vec3 v, vec3 base, float metallic, float roughness, float ao) {
    // KHR_materials_specular's appendix: the dielectric's F0 and F90, mixed by metallic with the
    // metal's (base colour, 1). With ior 1.5 and specular 1: F0 = 0.04, F90 = 1.
    vec3 dielectric_f0;
    float dielectric_f90;
    dielectricFresnel(dielectric_f0, dielectric_f90);
    vec3 f0 = mix(dielectric_f0, base, metallic);
    vec3 f90 = mix(vec3(dielectric_f90), vec3(1.0), metallic);
    float n_dot_v = max(dot(n, v), 1e-4);
    // Point lights have no size: a floor on roughness keeps their highlights finite.
    float light_roughness = max(roughness, 0.03);
    float alpha = light_roughness * light_roughness;
    // Shading happens in the mirror world (planar reflections); world space is R⁻¹ away, where
    // the environment and the shadows are looked up (R orthogonal: directions go back through Rᵀ).
    mat3 to_world = transpose(mat3(view_block.reflection));
    vec3 n_world = to_world * n;
    vec3 position_world = (view_block.inverse_reflection * vec4(v_position, 1.0)).xyz;
    vec3 radiance_out = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 l;
        float falloff = lightArriving(i, l);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
#ifdef SHADOWS
        falloff *= shadowVisibility(i, position_world, n_world);
#endif
        vec3 h = normalize(l + v);
        vec3 f = fresnelSchlick(f0, f90, dot(h, v));
        vec3 specular = distributionGgx(max(dot(n, h), 0.0), alpha) *
                        geometrySmith(n_dot_v, n_dot_l, light_roughness) * f / (4.0 * n_dot_v * n_dot_l);
        vec3 diffuse = (1.0 - f) * (1.0 - metallic) * base / kPi;
        radiance_out += (diffuse + specular) * view_light_color[i].rgb * falloff * n_dot_l;
    }

    // The environment, looked up in world space.
    vec3 r_world = to_world * reflect(-v, n);
#ifdef BOX_PROJECTION
    r_world = boxProjected(position_world, r_world);
#endif
    // Split-sum with the roughness-aware Schlick term (Fdez-Agüera's form of Karis 2013): a
    // perfect mirror (metallic 1, roughness 0, white) returns the environment exactly.
    vec3 f_env = material_switches.z != 0.0
                     ? f0 + (max(f90 * (1.0 - roughness), f0) - f0) * pow5(1.0 - n_dot_v)
                     : f0;
    vec3 irradiance = environment(n_world, u_env_max_lod);
    vec3 specular_env = material_switches.y != 0.0 ? environment(r_world, roughness * u_env_max_lod) : vec3(0.0);
    vec3 k_diffuse = (1.0 - f_env) * (1.0 - metallic);
#ifdef SSR_GBUFFER
    ssr_f_env = f_env * ao;
    ssr_fallback = specular_env;
    ssr_roughness = roughness;
#endif
    return radiance_out + (k_diffuse * base * irradiance + f_env * specular_env) * ao;
}

#ifdef CLEARCOAT
// KHR_materials_clearcoat: the coat's own GGX lobe (F0 0.04, F90 1, its roughness and normal
// `n_coat`) under the lights and the environment, with the split-sum's Fresnel as the base's has
// it. The caller lays it over the base: base · (1 − clearcoat · Fc) + clearcoat · coat,
// Fc = Schlick(0.04, n·v) (the extension's fresnel_coat).
vec3 clearcoatLayer(vec3 n_coat, float roughness, vec3 v) {
    float n_dot_v = max(dot(n_coat, v), 1e-4);
    float light_roughness = max(roughness, 0.03);
    float alpha = light_roughness * light_roughness;
    vec3 radiance_out = vec3(0.0);
    mat3 to_world = transpose(mat3(view_block.reflection));
    vec3 position_world = (view_block.inverse_reflection * vec4(v_position, 1.0)).xyz;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 l;
        float falloff = lightArriving(i, l);
        float n_dot_l = dot(n_coat, l);
        if (n_dot_l <= 0.0) continue;
#ifdef SHADOWS
        falloff *= shadowVisibility(i, position_world, to_world * n_coat);
#endif
        vec3 h = normalize(l + v);
        vec3 f = fresnelSchlick(vec3(0.04), dot(h, v));
        vec3 specular = distributionGgx(max(dot(n_coat, h), 0.0), alpha) *
                        geometrySmith(n_dot_v, n_dot_l, light_roughness) * f / (4.0 * n_dot_v * n_dot_l);
        radiance_out += specular * view_light_color[i].rgb * falloff * n_dot_l;
    }
    if (material_switches.y == 0.0) return radiance_out;
    vec3 r_world = to_world * reflect(-v, n_coat);
#ifdef BOX_PROJECTION
    r_world = boxProjected(position_world, r_world);
#endif
    vec3 f0 = vec3(0.04);
    vec3 f_env = material_switches.z != 0.0 ? f0 + (max(vec3(1.0 - roughness), f0) - f0) * pow5(1.0 - n_dot_v) : f0;
    return radiance_out + f_env * environment(r_world, roughness * u_env_max_lod);
}
#endif

void main() {
    // glTF 2.0 §3.7.2.1: COLOR_0 multiplies the base colour. A variant: where a mesh has none,
    // its four interpolants and their fetch go.
#ifdef VERTEX_COLOR
    vec3 linear_factors = v_color.rgb;
    float alpha = material_base.a * v_color.a;
#else
    vec3 linear_factors = vec3(1.0);
    float alpha = material_base.a;
#endif
#ifdef BASE_COLOR_MAP
    vec4 texel = texture(u_base_color_texture, textureUv(kBaseColorSlot));
    linear_factors *= texel.rgb;
    alpha *= texel.a;
#endif
    vec3 base = material_base.rgb * linear_factors;
#if defined(ALPHA_MASK) && !defined(MIRROR_SURFACE) && !defined(MIRROR_TEXTURE)
    // A mirror's own surface is always opaque: its stencil mark covers all of it.
    if (alpha < u_alpha_cutoff) discard;
#endif
    // The map perturbs the front face's normal; the back face's is its opposite (as the glTF
    // sample viewer turns the whole frame), so one map serves both sides.
    vec3 n = normalMapped(normalize(v_normal));
    if (!gl_FrontFacing) n = -n;  // double-sided surfaces and the back of mirrors
    vec3 v = normalize(view_eye.xyz - v_position);
#ifdef CLEARCOAT
    // The coat here, once for its layer and for SSR's weight below.
    Coat coat = coatHere();
    vec3 n_coat = gl_FrontFacing ? coat.normal : -coat.normal;
    float coat_fresnel = fresnelSchlick(vec3(0.04), dot(n_coat, v)).r;  // Fc
#endif

    vec3 radiance;
#ifdef UNLIT
    // The colour is a display value (docs/scene-format.md); the map's texels and COLOR_0 are
    // linear (the map decoded from sRGB), so they scale its linear value: a texel under a white
    // colour displays as stored, as glTF's KHR_materials_unlit shows it.
    radiance = fromDisplay(srgbEncode(srgbDecode(material_base.rgb) * linear_factors));
#else
    {
        float metallic = material_emission.a;
        float roughness = material_env.a;
#ifdef METALLIC_ROUGHNESS_MAP
        vec4 mr = texture(u_metallic_roughness_texture, textureUv(kMetallicRoughnessSlot));
        roughness *= mr.g;
        metallic *= mr.b;
#endif
        // glTF 2.0 §3.9.4: occluded = 1 + strength · (ao − 1).
        float ao = 1.0;
#ifdef OCCLUSION_MAP
        ao = mix(1.0, texture(u_occlusion_texture, textureUv(kOcclusionSlot)).r, u_occlusion_strength);
#endif
        // §3.9.5: emissiveFactor × emissiveTexture (sRGB); KHR_materials_emissive_strength is
        // folded into u_emissive at import.
        vec3 emissive = material_emission.rgb;
#ifdef EMISSIVE_MAP
        emissive *= texture(u_emissive_texture, textureUv(kEmissiveSlot)).rgb;
#endif
        radiance = shade(n, v, base, metallic, clamp(roughness, 0.0, 1.0), ao);
#ifdef CLEARCOAT
        radiance = radiance * (1.0 - coat.factor * coat_fresnel) + coat.factor * clearcoatLayer(n_coat, coat.roughness, v);
#endif
        radiance += emissive;
    }
#endif
    vec3 surface = radiance;

#ifdef MIRROR_SURFACE
    float weight = mirror_blend.a;
    if (mirror_fresnel) weight = fresnelSchlick(vec3(mirror_blend.a), dot(n, v)).r;
#ifdef DISPLAY_OUT
    vec3 reflection = texelFetch(u_reflected_radiance, ivec2(gl_FragCoord.xy), 0).rgb;
    o_color = vec4(surface * (1.0 - weight) + reflection * mirror_blend.rgb * weight, 1.0);
#else
    o_color = vec4(surface * (1.0 - weight), 1.0);
    o_reflection_weight = vec4(mirror_blend.rgb * weight, 0.0);
#endif
#elif defined(MIRROR_TEXTURE)
    // The same blend as the stencil mirror's, in radiance: surface · (1 − F) + reflection · F · tint.
    float weight = mirror_blend.a;
    if (mirror_fresnel) weight = fresnelSchlick(vec3(mirror_blend.a), dot(n, v)).r;
    vec3 n_geometric = gl_FrontFacing ? normalize(v_normal) : -normalize(v_normal);
    vec2 lookup = reflectionLookup(n_geometric, n, v);
    vec4 reflection = textureLod(u_reflection, lookup, 0.0);
    // A rough mirror's texture holds the sharp picture with its blur radii (level 0) and the
    // blurred one at half resolution (level 1), whose alpha is the smallest radius under each
    // of its texels: where the radius here and under all four level-1 texels around passes a
    // texel, the blurred, so that a half-resolution texel never softens a sharp edge next to it.
    if (u_reflection_blurred != 0) {
        ivec2 size = textureSize(u_reflection, 1);
        ivec2 corner = ivec2(floor(lookup * vec2(size) - 0.5));
        float radius = reflection.a;
        for (int k = 0; k < 4; ++k)
            radius = min(radius, texelFetch(u_reflection, clamp(corner + ivec2(k & 1, k >> 1), ivec2(0), size - 1), 1).a);
        reflection.rgb = mix(reflection.rgb, textureLod(u_reflection, lookup, 1.0).rgb, smoothstep(0.5, 1.5, radius));
    }
    o_color = vec4(surface * (1.0 - weight) + reflection.rgb * mirror_blend.rgb * weight, 1.0);
    // The blurred texture carries each texel's radius in alpha (reflection_blur.frag).
    if (u_reflection_debug == 1) o_color = vec4(reflection.rgb, 1.0);
    if (u_reflection_debug == 2) o_color = vec4(fromDisplay(radiusColor(u_reflection_blurred != 0 ? reflection.a : 0.0)), 1.0);
#else
    o_color = vec4(surface, material_switches.x == 2.0 ? clamp(alpha, 0.0, 1.0) : 1.0);
#endif
#ifdef DISPLAY_OUT
    // Output::DisplayedImage: display.frag's tone curve here, its sRGB encoding the target's.
    o_color.rgb = acesFit(max(o_color.rgb, vec3(0.0)));
#endif
#ifdef SSR_GBUFFER
    // Source: 0.25 unlit (no reflection), 0.5 a uniform environment, 0.75 the environment's cube,
    // 1 the object's probe; 0 (the clear value) where this pass drew nothing: sky, mirrors.
#if defined(UNLIT)
    float source = 0.25;
#elif defined(ENVIRONMENT_CUBE)
    float source = u_env_is_probe != 0 ? 1.0 : 0.75;
#else
    float source = 0.5;
#endif
#ifdef CLEARCOAT
    // The base's reflection lies under the coat, dimmed by it as above.
    ssr_f_env *= 1.0 - coat.factor * coat_fresnel;
#endif
#ifdef UNLIT
    o_ssr_normal = vec4(vec3(0.0), ssr_roughness);
#else
    o_ssr_normal = vec4(n, ssr_roughness);
#endif
    o_ssr_weight = vec4(material_switches.y != 0.0 ? ssr_f_env : vec3(0.0), source);
    o_ssr_fallback = vec4(ssr_fallback, 1.0);
#endif
}
