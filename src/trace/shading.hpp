// The terms of src/shaders/mesh.frag on the CPU, one function per GLSL function, so that the
// reference shades exactly as the rasterizer does (same constants, same clamps), and the
// estimators of the environment integral that the rasterizer's prefiltered lookup approximates.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "trace/sampling.hpp"

// Internal to libspeculum: hidden, so that the library calls these helpers directly (no PLT,
// no interposition) and may inline them.
#pragma GCC visibility push(hidden)
namespace speculum::trace {

inline float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Trowbridge-Reitz / GGX normal distribution, alpha = roughness² (Karis 2013): mesh.frag.
inline float distributionGgx(float n_dot_h, float alpha) {
    const float a2 = alpha * alpha;
    const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

// Smith-Schlick with a given k: k = (r + 1)² / 8 for analytic lights, α / 2 for image-based
// lighting (Karis 2013, "Real Shading in Unreal Engine 4", p. 3).
inline float geometrySmithK(float n_dot_v, float n_dot_l, float k) {
    return (n_dot_v / (n_dot_v * (1.0f - k) + k)) * (n_dot_l / (n_dot_l * (1.0f - k) + k));
}

// x⁵ by multiplication: powf is the costliest call of a shaded hit.
inline float pow5(float x) {
    const float x2 = x * x;
    return x2 * x2 * x;
}

inline glm::vec3 fresnelSchlick(glm::vec3 f0, float cos_theta) {
    return f0 + (1.0f - f0) * pow5(1.0f - std::clamp(cos_theta, 0.0f, 1.0f));
}

// With a reflectance F90 at grazing angles (KHR_materials_specular): mesh.frag.
inline glm::vec3 fresnelSchlick(glm::vec3 f0, glm::vec3 f90, float cos_theta) {
    return f0 + (f90 - f0) * pow5(1.0f - std::clamp(cos_theta, 0.0f, 1.0f));
}

// The split-sum's roughness-aware Schlick term of mesh.frag (Fdez-Agüera's form of Karis 2013),
// always with Fresnel: the reference ignores render.fresnel.
inline glm::vec3 environmentFresnel(glm::vec3 f0, glm::vec3 f90, float n_dot_v, float roughness) {
    return f0 + (glm::max(f90 * (1.0f - roughness), f0) - f0) * pow5(1.0f - n_dot_v);
}

// What mesh.frag's shade() computes once before its light loop, and the per-surface factors of
// directLight's terms.
struct SurfaceTerms {
    glm::vec3 n, v, base;
    float metallic;
    glm::vec3 f0;           // mix(dielectric F0, base, metallic)
    glm::vec3 f90;          // mix(dielectric F90, 1, metallic)
    float n_dot_v;          // max(n·v, 1e-4)
    float n_dot_v_raw;      // n·v
    float light_roughness;  // max(roughness, 0.03): point lights have no size, highlights stay finite
    float alpha;            // light_roughness²
    float k;                // Smith-Schlick for analytic lights: (r + 1)² / 8
    float a2_minus_1;       // α² − 1
    float specular_scale;   // α² / (4π g_v), g_v = (n·v)(1 − k) + k (see directLight)
    glm::vec3 diffuse;      // (1 − metallic) · base / π

    SurfaceTerms(glm::vec3 n_, glm::vec3 v_, glm::vec3 base_, float metallic_, float roughness,
                 glm::vec3 dielectric_f0 = glm::vec3(0.04f), float dielectric_f90 = 1.0f)
        : n(n_), v(v_), base(base_), metallic(metallic_), f0(glm::mix(dielectric_f0, base_, metallic_)),
          f90(glm::mix(glm::vec3(dielectric_f90), glm::vec3(1.0f), metallic_)),
          n_dot_v(std::max(glm::dot(n_, v_), 1e-4f)), n_dot_v_raw(glm::dot(n_, v_)),
          light_roughness(std::max(roughness, 0.03f)),
          alpha(light_roughness * light_roughness), k((light_roughness + 1.0f) * (light_roughness + 1.0f) / 8.0f) {
        const float a2 = alpha * alpha;
        a2_minus_1 = a2 - 1.0f;
        specular_scale = a2 / (4.0f * kPi * (n_dot_v * (1.0f - k) + k));
        diffuse = base * ((1.0f - metallic) * (1.0f / kPi));  // one division, folded at compile time
    }
};

// common.glsl's lightAttenuation for a positional light `to_light` away (unnormalised): the
// inverse square windowed by the range, times the spot cone (KHR_lights_punctual).
inline float lightAttenuation(glm::vec3 to_light, glm::vec3 axis, float range, glm::vec2 cone) {
    const float d2 = glm::dot(to_light, to_light);
    float falloff = 1.0f / std::max(d2, 1e-4f);
    if (range > 0.0f) {
        const float ratio2 = d2 / (range * range);
        falloff *= std::clamp(1.0f - ratio2 * ratio2, 0.0f, 1.0f);
    }
    const float cos_axis = glm::dot(-glm::normalize(to_light), axis);
    const float spot = std::clamp(cos_axis * cone.x + cone.y, 0.0f, 1.0f);
    return falloff * spot * spot;
}

// One light's contribution, the body of mesh.frag's light loop: `to_light` towards the light
// (any length), `falloff` its attenuation (1 for directional lights).
// mesh.frag's specular D G F / (4 (n·v)(n·l)), with D = α² / (π d²), d = (n·h)²(α² − 1) + 1, and
// G = (n·v)(n·l) / (g_v g_l), g_x = (n·x)(1 − k) + k: the (n·v)(n·l) cancel, leaving
// α² F / (4π d² g_v g_l). h = (l + v) / |l + v| is never formed: |l + v|² = 2 + 2 l·v = q, so
// (n·h)² = (n·l + n·v)² / q, d = ((n·l + n·v)²(α² − 1) + q) / q, and v·h = sqrt((1 + l·v) / 2).
inline glm::vec3 directLight(const SurfaceTerms& s, glm::vec3 to_light, float falloff, glm::vec3 light_color) {
    const glm::vec3 l = glm::normalize(to_light);
    const float n_dot_l = glm::dot(s.n, l);
    if (n_dot_l <= 0.0f) return glm::vec3(0.0f);
    const float l_dot_v = glm::dot(l, s.v);
    const float q = 2.0f + 2.0f * l_dot_v;
    // max(n·h, 0) as mesh.frag clamps it: n·h has the sign of n·l + n·v.
    const float n_dot_h_q = std::max(n_dot_l + s.n_dot_v_raw, 0.0f);  // n·h · sqrt(q)
    const float d_q = n_dot_h_q * n_dot_h_q * s.a2_minus_1 + q;         // d · q
    const float g_l = n_dot_l * (1.0f - s.k) + s.k;
    const glm::vec3 f = fresnelSchlick(s.f0, s.f90, std::sqrt(std::max(0.5f + 0.5f * l_dot_v, 0.0f)));
    const glm::vec3 specular = f * (s.specular_scale * q * q / (d_q * d_q * g_l));
    const glm::vec3 diffuse = (1.0f - f) * s.diffuse;
    return (diffuse + specular) * light_color * (falloff * n_dot_l);
}

// The weight of one direction l = reflect(−v, h), h drawn from the visible normals
// (sampleGgxVisibleNormal), in the estimate of ∫ f_spec L cos dl with mesh.frag's specular
// f = D G F / (4 (n·v)(n·l)) and Smith-Schlick G at k = α / 2 (Karis 2013's IBL remap):
// pdf(l) = G1(v) D / (4 n·v), so f cos / pdf = F(v·h) G(l, v) / G1(v), bounded where the
// classic D(h)(n·h) sampling's F G (v·h) / ((n·h)(n·v)) explodes at grazing views.
// Zero for directions below the surface.
inline glm::vec3 ggxSampleWeight(glm::vec3 n, glm::vec3 v, glm::vec3 h, glm::vec3 l, glm::vec3 f0, glm::vec3 f90,
                                 float alpha) {
    const float n_dot_l = glm::dot(n, l), n_dot_v = std::max(glm::dot(n, v), 1e-4f);
    const float v_dot_h = glm::dot(v, h);
    if (n_dot_l <= 0.0f || v_dot_h <= 0.0f) return glm::vec3(0.0f);
    // G / G1 = (n·l)(n·v + sqrt(α² + (1 − α²)(n·v)²)) / (2 g_v g_l), g_x = (n·x)(1 − k) + k,
    // k = α / 2: geometrySmithK over smithG1Ggx with the (n·v) cancelled, one division.
    const float k = alpha / 2.0f, a2 = alpha * alpha;
    const float g_v = n_dot_v * (1.0f - k) + k, g_l = n_dot_l * (1.0f - k) + k;
    const float ratio = n_dot_l * (n_dot_v + std::sqrt(a2 + (1.0f - a2) * n_dot_v * n_dot_v)) / (2.0f * g_v * g_l);
    return fresnelSchlick(f0, f90, v_dot_h) * ratio;
}

}  // namespace speculum::trace
#pragma GCC visibility pop
