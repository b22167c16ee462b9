// speculum::traceImage: the reference. Speculum's shading model (src/shaders/mesh.frag) with
// every reflection computed by rays: planar mirrors by one reflected ray, the specular
// environment term of lit surfaces by the integral that the rasterizer's prefiltered lookup
// approximates. Camera rays through the rasterizer's pixel grid, tiles in parallel, numbers from a
// counter-based hash.
//
// What the reference decides, where the rasterizer approximates:
// - Lit: mesh.frag's light loop exactly (no shadows, as the rasterizer has none) + emissive +
//   the environment term f_env·∫spec + k_d·base·E_env(n). The specular integral is sampled (GGX
//   visible normals) and traced: reflections see the scene. The diffuse term reads the
//   ENVIRONMENT alone, E_env(n) = (1/π)∫ L_env(l) (n·l) dl, exactly as the rasterizer's
//   irradiance lookup does: the shading model has no diffuse interreflection, and a reference
//   that added it would light closed rooms far brighter than any raster variant, drowning the
//   reflection differences the comparison exists to show. A uniform colour gives E_env exactly
//   (no sampling); a cube map or panorama one cosine-sampled lookup per shaded point, no ray.
// - Depth: a mirror reflects while depth < max_depth; a lit surface traces its specular term
//   while depth < max_depth and reads the environment itself at the last level.
// - Mirrors blend in linear radiance; render switches that describe rasterizer artifacts
//   (stencil, clip planes, winding, probes, MSAA, fresnel, ...) are ignored; probes do not exist.
// - Cost: one ray per camera sample and per level (a mirror's reflected ray, or a lit surface's
//   specular ray; a mirror's own surface adds its specular ray). Beyond the pixel's own surface,
//   a specular term worth under 2 % of the pixel is estimated by Russian roulette (unbiased).
// - The reflection mask (TraceResult::reflection): a sample counts when its primary hit is a
//   reflecting mirror, or a lit surface whose specular environment term is at least 2 % of its
//   outgoing radiance (luminance); the diffuse term is not a reflection.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/display.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"
#include "speculum/trace.hpp"
#include "trace/embree_scene.hpp"
#include "trace/environment.hpp"
#include "trace/sampling.hpp"
#include "trace/shading.hpp"
#include "util/memory.hpp"

namespace speculum {

namespace {

using namespace trace;

constexpr int kTileSize = 16;
// A lit pixel counts as depending on a reflection when its specular environment term is at least this
// share of its outgoing radiance (luminance): below 2 % a change in the reflection stays under
// about one 8-bit display step over most of the tone curve, so no technique can be told apart.
constexpr float kReflectionShare = 0.02f;
// Below this luminance a term's weight is skipped: it could not change an 8-bit pixel.
constexpr float kNegligibleWeight = 1e-4f;
// Path weight (luminance) under which a specular term is estimated by Russian roulette: 2 % of
// the pixel, the mask's own threshold for a reflection that matters.
constexpr float kRouletteWeight = 0.02f;
// Roughness under which the specular lobe is a single reflected ray (the GGX sampler loses
// precision as α → 0).
constexpr float kMirrorRoughness = 1e-3f;

struct TraceLight {
    glm::vec3 position_or_direction;  // point and spot: position; directional: towards the light
    glm::vec3 color;                  // colour × intensity
    bool point = true;                // positional: point or spot
    glm::vec3 axis{0.0f};             // spot: where it shines
    float range = 0.0f;
    glm::vec2 cone{0.0f, 1.0f};       // Light::coneScaleOffset
    bool casts_shadows = false;       // render.shadows and the light's own switch
};

// What a ray hit, in world space, as mesh.frag sees a fragment.
struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 geometric_normal;  // unit, on the side the ray came from
    glm::vec3 normal;            // shading normal: interpolated, unit, negated on a back face
    glm::vec3 coat_normal;       // the same without the normal map (KHR_materials_clearcoat)
    glm::vec2 uv, uv1;  // TEXCOORD_0 and TEXCOORD_1, times the material's uv_scale
    glm::vec4 color;    // the vertex colour, interpolated
    const Object* object;
    const Material* material;
};

class Tracer {
public:
    Tracer(const Scene& scene, const EmbreeScene& rays, int max_depth)
        : scene_(scene), rays_(rays), environment_(scene.environment), max_depth_(max_depth) {
        // The rasterizer passes at most kMaxLights lights (draw_context.cpp).
        const std::size_t count = std::min<std::size_t>(scene.lights.size(), gpu::kMaxLights);
        for (std::size_t i = 0; i < count; ++i) {
            const Light& l = scene.lights[i];
            lights_.push_back({l.positional() ? l.position : -l.direction, l.color * l.intensity, l.positional(),
                               l.direction, l.range, l.coneScaleOffset(), scene.render.shadows && l.cast_shadows});
        }
        mirror_planes_.resize(scene.objects.size());
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
            if (scene.objects[i].mirror) mirror_planes_[i] = scene.objects[i].worldMirrorPlane();
    }

    // A rough (texture) mirror's reflected direction. The rasterizer blurs the mirror image by
    // the spread of reflected directions and keeps the mirror's own weight, so the reference
    // draws that spread alone: GGX's visible normals (Heitz 2018) reflected, without the
    // lobe's F·G2/G1 (the blend's weight stays reflectivity, with Fresnel where asked).
    static glm::vec3 roughMirrorDirection(const Mirror& mirror, const Plane& plane, bool from_front, glm::vec3 v,
                                          SampleRng& rng) {
        const glm::vec3 n = from_front ? plane.normal : -plane.normal;
        const float alpha = mirror.roughness * mirror.roughness;
        const glm::vec3 h = sampleGgxVisibleNormal(n, v, alpha, rng.next2());
        glm::vec3 r = 2.0f * glm::dot(v, h) * h - v;  // reflect(−v, h)
        // Below the surface: folded back above it, as the blurred image has nothing there.
        const float below = glm::dot(r, n);
        if (below < 0.0f) r -= 2.0f * below * n;
        return glm::normalize(r);
    }

    // Radiance arriving at the ray's origin from direction d. `reflection`, where given, is set
    // when the value depends on a reflection (for TraceResult::reflection). `path_weight`: the
    // luminance of what the pixel multiplies this value by (1 for a camera ray), for roulette.
    glm::vec3 radiance(glm::vec3 origin, glm::vec3 d, float t_near, float t_far, int depth, float path_weight,
                       SampleRng& rng, long long& ray_count, bool* reflection) const {
        ++ray_count;
        Hit hit;
        if (!rays_.intersect(origin, d, t_near, t_far, hit)) return environment_.radiance(d);
        const SurfacePoint sp = surfaceAt(hit, origin, d);
        const glm::vec3 v = -d;
        // mesh.frag's alpha modes (glTF 2.0 §3.9.4) on every surface but a mirror's: MASK lets the
        // ray through below the cutoff; BLEND composites the surface over what lies behind it
        // along the same ray (as the rasterizer's back-to-front blending does between objects).
        const Material& material = *sp.material;
        if (material.alpha_mode != AlphaMode::Opaque && !sp.object->mirror) {
            const float alpha = hit.part->alpha(hit.triangle, hit.u, hit.v);
            const float t_behind = hit.t + 1e-4f * (1.0f + hit.t);
            if (material.alpha_mode == AlphaMode::Mask && alpha < material.alpha_cutoff)
                return radiance(origin, d, t_behind, t_far, depth, path_weight, rng, ray_count, reflection);
            if (material.alpha_mode == AlphaMode::Blend) {
                const float a = std::clamp(alpha, 0.0f, 1.0f);
                const glm::vec3 front = shade(sp, v, depth, path_weight * a, rng, ray_count, reflection);
                const glm::vec3 behind =
                    radiance(origin, d, t_behind, t_far, depth, path_weight * (1.0f - a), rng, ray_count, nullptr);
                return a * front + (1.0f - a) * behind;
            }
        }

        if (sp.object->mirror) {
            const Mirror& mirror = *sp.object->mirror;
            const Plane& plane = mirror_planes_[std::size_t(sp.object - scene_.objects.data())];
            // reflectThrough: the mirror reflects towards its front, or either side when two-sided.
            const bool from_front = glm::dot(d, plane.normal) < 0.0f;
            if (depth < max_depth_ && (from_front || mirror.two_sided)) {
                if (reflection) *reflection = true;
                float weight = mirror.reflectivity;
                if (mirror.fresnel) weight = fresnelSchlick(glm::vec3(mirror.reflectivity), glm::dot(sp.normal, v)).r;
                const glm::vec3 surface = shade(sp, v, depth, path_weight * (1.0f - weight), rng, ray_count, nullptr);
                glm::vec3 r = d - 2.0f * glm::dot(d, plane.normal) * plane.normal;
                if (mirror.roughness > 0.0f) r = roughMirrorDirection(mirror, plane, from_front, v, rng);
                const glm::vec3 reflected =
                    radiance(offsetOrigin(sp, r), r, 0.0f, std::numeric_limits<float>::infinity(), depth + 1,
                             path_weight * weight * luminance(mirror.tint), rng, ray_count, nullptr);
                // Blended in linear radiance: result = surface · (1 − w) + reflection · w · tint.
                return surface * (1.0f - weight) + mirror.tint * weight * reflected;
            }
            // Seen from behind, or past the last level: its base material (frame_plan.cpp).
        }
        return shade(sp, v, depth, path_weight, rng, ray_count, reflection);
    }

private:
    SurfacePoint surfaceAt(const Hit& hit, glm::vec3 origin, glm::vec3 d) const {
        const WorldPart& part = *hit.part;
        const std::uint32_t i0 = part.indices[3 * hit.triangle], i1 = part.indices[3 * hit.triangle + 1],
                            i2 = part.indices[3 * hit.triangle + 2];
        const float w0 = 1.0f - hit.u - hit.v, w1 = hit.u, w2 = hit.v;
        SurfacePoint sp;
        sp.object = &scene_.objects[std::size_t(part.object)];
        sp.material = &sp.object->parts[std::size_t(part.part)].material;
        sp.position = origin + hit.t * d;
        const glm::vec3 face = hit.geometric_normal;
        const bool front = part.frontFacing(face, d);  // gl_FrontFacing
        const float face_length = glm::length(face);
        sp.geometric_normal = face_length > 0.0f ? face / face_length : -d;
        if (!front) sp.geometric_normal = -sp.geometric_normal;
        glm::vec3 n = w0 * part.normals[i0] + w1 * part.normals[i1] + w2 * part.normals[i2];
        const float n_length = glm::length(n);
        n = n_length > 0.0f ? n / n_length : sp.geometric_normal;
        sp.uv = (w0 * part.uvs[i0] + w1 * part.uvs[i1] + w2 * part.uvs[i2]) * sp.material->uv_scale;
        const Vertex &a = part.vertices[i0], &b = part.vertices[i1], &c = part.vertices[i2];
        sp.uv1 = (w0 * a.uv1 + w1 * b.uv1 + w2 * c.uv1) * sp.material->uv_scale;
        // As GL interpolates the normalised bytes: each converted to 0..1 first.
        sp.color = (w0 * glm::vec4(a.color) + w1 * glm::vec4(b.color) + w2 * glm::vec4(c.color)) / 255.0f;
        const Material& material = *sp.material;
        const auto tangent = [&] { return w0 * part.tangents[i0] + w1 * part.tangents[i1] + w2 * part.tangents[i2]; };
        // The coat's normal: its own map's, or the surface's without the base's map.
        glm::vec3 coat = n;
        if (material.clearcoat_normal_texture >= 0)
            coat = tangentFrameNormal(n, tangent(), texel(material.clearcoat_normal_texture, textureUv(sp, material.clearcoat_normal_uv)),
                                      material.clearcoat_normal_scale, material.clearcoat_normal_uv, material.uv_scale);
        sp.coat_normal = front ? coat : -coat;
        if (material.normal_texture >= 0)
            n = tangentFrameNormal(n, tangent(),
                                   texel(material.normal_texture, textureUv(sp, material.normal_uv) + sp.object->normal_offset),
                                   material.normal_scale, material.normal_uv, material.uv_scale);
        sp.normal = front ? n : -n;  // mesh.frag: if (!gl_FrontFacing) n = -n
        return sp;
    }

    // Texture `index` at uv through its sampler (GL_SRGB8_ALPHA8's decoding first where `decode`).
    glm::vec3 texel(int index, glm::vec2 uv, const float* decode = nullptr) const {
        return textureRgb8(scene_.textures[std::size_t(index)], uv, scene_.sampler(index), decode);
    }

    // mesh.frag textureUv(): a texture's coordinate set through its KHR_texture_transform.
    static glm::vec2 textureUv(const SurfacePoint& sp, const TextureTransform& t) { return trace::textureUv(sp.uv, sp.uv1, t); }

    // mesh.frag tangentFrameNormal(): a tangent-space normal map's texel (glTF 2.0 §3.9.3), its
    // (2c − 1) with X and Y scaled, in the frame (t, b, n), b = cross(n, t) · w, turned to where
    // the map's KHR_texture_transform `uv` draws it: t' along ∂P/∂u' (L⁻¹'s first column, with
    // ∂P/∂u along t and ∂P/∂v along −b), b' = cross(n, t') · w · sign(det L), L the transform
    // after `uv_scale`.
    static glm::vec3 tangentFrameNormal(glm::vec3 n, glm::vec4 tangent, glm::vec3 texel, float scale, const TextureTransform& uv,
                                        glm::vec2 uv_scale) {
        glm::vec3 t = glm::vec3(tangent) - n * glm::dot(n, glm::vec3(tangent));
        if (glm::dot(t, t) < 1e-12f) return n;
        t = glm::normalize(t);
        const float w = tangent.w < 0.0f ? -1.0f : 1.0f;
        glm::vec3 b = glm::cross(n, t) * w;
        const glm::mat2 uv_linear = glm::mat2(uv.matrix()) * glm::mat2(uv_scale.x, 0.0f, 0.0f, uv_scale.y);
        if (const float det = glm::determinant(uv_linear); std::abs(det) > 1e-12f) {
            const glm::vec2 du = glm::inverse(uv_linear)[0];
            t = glm::normalize(du.x * t - du.y * b);
            b = glm::cross(n, t) * w * (det < 0.0f ? -1.0f : 1.0f);
        }
        glm::vec3 m = texel * 2.0f - 1.0f;
        m.x *= scale;
        m.y *= scale;
        const glm::vec3 mapped = t * m.x + b * m.y + n * m.z;
        return glm::dot(mapped, mapped) > 1e-12f ? glm::normalize(mapped) : n;
    }

    // A secondary ray leaves from just off the surface, on the side it travels to, by an amount
    // that grows with the coordinates' size (float spacing is relative).
    static glm::vec3 offsetOrigin(const SurfacePoint& sp, glm::vec3 direction) {
        const glm::vec3 a = glm::abs(sp.position);
        const float epsilon = 2e-5f * (1.0f + std::max(a.x, std::max(a.y, a.z)));
        const float side = glm::dot(sp.geometric_normal, direction) >= 0.0f ? 1.0f : -1.0f;
        return sp.position + sp.geometric_normal * (side * epsilon);
    }

    // Towards the light from the point: unnormalised for point and spot lights.
    static glm::vec3 towards(const TraceLight& light, const SurfacePoint& sp) {
        return light.point ? light.position_or_direction - sp.position : light.position_or_direction;
    }

    // mesh.frag's lightArriving × shadowVisibility: the light's attenuation where it reaches a
    // surface facing it (normal n), 0 where something lies between. The shadow ray answers
    // exactly what the shadow maps approximate.
    float arriving(const TraceLight& light, const SurfacePoint& sp, glm::vec3 n, glm::vec3 to_light,
                   long long& ray_count) const {
        const float attenuation = light.point ? lightAttenuation(to_light, light.axis, light.range, light.cone) : 1.0f;
        if (attenuation <= 0.0f || glm::dot(n, to_light) <= 0.0f) return 0.0f;
        if (light.casts_shadows) {
            ray_count += 1;
            const float distance = light.point ? glm::length(to_light) : std::numeric_limits<float>::infinity();
            const glm::vec3 l = glm::normalize(to_light);
            if (rays_.occluded(offsetOrigin(sp, l), l, 0.0f, distance)) return 0.0f;
        }
        return attenuation;
    }

    // mesh.frag main() and shade(), with the specular environment term traced.
    glm::vec3 shade(const SurfacePoint& sp, glm::vec3 v, int depth, float path_weight, SampleRng& rng,
                    long long& ray_count, bool* reflection) const {
        const Material& material = *sp.material;
        glm::vec3 linear_factors = glm::vec3(sp.color);  // COLOR_0 multiplies the base colour
        // Base colour textures are sRGB (GL_SRGB8_ALPHA8: decoded before filtering); v = 0 is row 0.
        if (material.base_color_texture >= 0)
            linear_factors *= texel(material.base_color_texture, textureUv(sp, material.base_color_uv), srgbDecodeTable());
        // Unlit: the colour is a display value and the factors scale its linear value (mesh.frag).
        if (material.unlit) return fromDisplay(srgbEncode(srgbDecode(material.color) * linear_factors));
        const glm::vec3 base = material.color * linear_factors;

        float metallic = material.metallic, roughness = material.roughness;
        if (material.metallic_roughness_texture >= 0) {
            const glm::vec3 mr = texel(material.metallic_roughness_texture, textureUv(sp, material.metallic_roughness_uv));
            roughness *= mr.g;
            metallic *= mr.b;
        }
        roughness = std::clamp(roughness, 0.0f, 1.0f);
        const glm::vec3 n = sp.normal;
        // mesh.frag: occlusion darkens the environment's terms only (glTF 2.0 §3.9.4), and the
        // emissive texture is sRGB (§3.9.5).
        float ao = 1.0f;
        if (material.occlusion_texture >= 0)
            ao = 1.0f + material.occlusion_strength * (texel(material.occlusion_texture, textureUv(sp, material.occlusion_uv)).r - 1.0f);
        glm::vec3 emissive = material.emissive;
        if (material.emissive_texture >= 0)
            emissive *= texel(material.emissive_texture, textureUv(sp, material.emissive_uv), srgbDecodeTable());

        // mesh.frag dielectricFresnel(): KHR_materials_specular's textures scale its factors.
        glm::vec3 dielectric_f0 = material.dielectricF0();
        float dielectric_f90 = material.dielectricF90();
        if (material.specular_texture >= 0 || material.specular_color_texture >= 0) {
            float specular = material.specular;
            glm::vec3 color = material.specular_color;
            if (material.specular_texture >= 0)
                specular *= textureAlpha8(scene_.textures[std::size_t(material.specular_texture)],
                                          textureUv(sp, material.specular_uv), scene_.sampler(material.specular_texture));
            if (material.specular_color_texture >= 0)
                color *= texel(material.specular_color_texture, textureUv(sp, material.specular_color_uv), srgbDecodeTable());
            dielectric_f0 = material.dielectricF0(specular, color);
            dielectric_f90 = specular;
        }
        const SurfaceTerms terms(n, v, base, metallic, roughness, dielectric_f0, dielectric_f90);
        glm::vec3 direct(0.0f);
        for (const TraceLight& light : lights_) {
            const glm::vec3 to_light = towards(light, sp);
            const float share = arriving(light, sp, n, to_light, ray_count);
            if (share > 0.0f) direct += directLight(terms, to_light, share, light.color);
        }

        // The environment term: mesh.frag's f_env · specular_env + k_d · base · irradiance, the
        // specular lookup replaced by the integral it approximates, the irradiance by E_env(n).
        const glm::vec3 f0 = terms.f0;
        const glm::vec3 f_env = environmentFresnel(f0, terms.f90, terms.n_dot_v, roughness);
        const glm::vec3 diffuse_weight = (1.0f - f_env) * (1.0f - metallic) * base * ao;

        glm::vec3 specular_term(0.0f);
        // Russian roulette (Arvo and Kirk 1990): away from the pixel's own surface, a specular
        // term whose expected share of the pixel (path weight × f_env, by luminance) is under
        // kRouletteWeight is estimated with probability p = share / kRouletteWeight and divided
        // by p: the expectation is unchanged, and the dropped work is the reflections of
        // reflections that carry a few thousandths of the pixel.
        float specular_scale = 1.0f;
        bool trace_specular = luminance(f_env) > kNegligibleWeight;
        if (trace_specular && !reflection) {
            const float share = path_weight * luminance(f_env);
            if (share < kRouletteWeight) {
                const float p = share / kRouletteWeight;
                trace_specular = rng.next() < p;
                specular_scale = 1.0f / p;
            }
        }
        if (trace_specular) {
            glm::vec3 l, weight;
            if (roughness < kMirrorRoughness) {
                l = glm::reflect(-v, n);  // a perfect mirror: one direction, weighted as mesh.frag
                weight = f_env;
            } else {
                const float alpha = roughness * roughness;
                const glm::vec3 h = sampleGgxVisibleNormal(n, v, alpha, rng.next2());
                l = 2.0f * glm::dot(v, h) * h - v;  // reflect(−v, h)
                weight = ggxSampleWeight(n, v, h, l, f0, terms.f90, alpha);
            }
            weight *= specular_scale * ao;
            if (luminance(weight) > 0.0f)
                specular_term = weight * incoming(sp, l, depth, path_weight * luminance(weight), rng, ray_count);
        }
        glm::vec3 diffuse_term(0.0f);
        if (luminance(diffuse_weight) > kNegligibleWeight)
            diffuse_term = diffuse_weight * environment_.diffuse(n, rng);

        glm::vec3 base_out = direct + specular_term + diffuse_term;
        glm::vec3 reflected = specular_term;
        if (material.clearcoat > 0.0f) {
            // mesh.frag clearcoatLayer(): the coat's GGX lobe (F0 0.04, F90 1) under the lights and
            // its environment lobe traced as the base's is, over base · (1 − clearcoat · Fc).
            const glm::vec3 nc = sp.coat_normal;
            // mesh.frag coatHere(): the factors times their textures' R and G.
            float cc = material.clearcoat, rc = material.clearcoat_roughness;
            if (material.clearcoat_texture >= 0) cc *= texel(material.clearcoat_texture, textureUv(sp, material.clearcoat_uv)).r;
            if (material.clearcoat_roughness_texture >= 0)
                rc *= texel(material.clearcoat_roughness_texture, textureUv(sp, material.clearcoat_roughness_uv)).g;
            rc = std::clamp(rc, 0.0f, 1.0f);
            const float fc = fresnelSchlick(glm::vec3(0.04f), glm::dot(nc, v)).r;
            const SurfaceTerms coat(nc, v, glm::vec3(0.0f), 0.0f, rc);  // no base: its specular alone
            glm::vec3 coat_out(0.0f);
            for (const TraceLight& light : lights_) {
                const glm::vec3 to_light = towards(light, sp);
                const float share = arriving(light, sp, nc, to_light, ray_count);
                if (share > 0.0f) coat_out += directLight(coat, to_light, share, light.color);
            }
            glm::vec3 l, weight;
            if (rc < kMirrorRoughness) {
                l = glm::reflect(-v, nc);
                weight = environmentFresnel(glm::vec3(0.04f), glm::vec3(1.0f), coat.n_dot_v, rc);
            } else {
                const float alpha = rc * rc;
                const glm::vec3 h = sampleGgxVisibleNormal(nc, v, alpha, rng.next2());
                l = 2.0f * glm::dot(v, h) * h - v;
                weight = ggxSampleWeight(nc, v, h, l, glm::vec3(0.04f), glm::vec3(1.0f), alpha);
            }
            glm::vec3 coat_env(0.0f);
            if (luminance(weight) > 0.0f)
                coat_env = weight * incoming(sp, l, depth, path_weight * cc * luminance(weight), rng, ray_count);
            base_out = base_out * (1.0f - cc * fc) + cc * (coat_out + coat_env);
            reflected = specular_term * (1.0f - cc * fc) + cc * coat_env;
        }
        const glm::vec3 out = base_out + emissive;
        if (reflection && luminance(reflected) >= kReflectionShare * luminance(out)) *reflection = true;
        return out;
    }

    // L(l): traced, or, at the last level, the environment itself (as an object at the
    // rasterizer's last level reflects only its environment map).
    glm::vec3 incoming(const SurfacePoint& sp, glm::vec3 l, int depth, float path_weight, SampleRng& rng,
                       long long& ray_count) const {
        if (depth >= max_depth_) return environment_.radiance(l);
        return radiance(offsetOrigin(sp, l), l, 0.0f, std::numeric_limits<float>::infinity(), depth + 1,
                        path_weight, rng, ray_count, nullptr);
    }

    const Scene& scene_;
    const EmbreeScene& rays_;
    EnvironmentLookup environment_;
    int max_depth_;
    std::vector<TraceLight> lights_;
    std::vector<Plane> mirror_planes_;  // per object, world space (where it is a mirror)
};

void checkOptions(int width, int height, const TraceOptions& options) {
    if (width <= 0 || height <= 0)
        throw Error("", "size", "expected a width and height above 0, got " + std::to_string(width) + "x" +
                                    std::to_string(height));
    if (options.samples_per_pixel < 1 || options.samples_per_pixel > kMaxTraceSamples)
        throw Error("", "samples_per_pixel", "expected 1 to " + std::to_string(kMaxTraceSamples) + ", got " +
                                                 std::to_string(options.samples_per_pixel));
    if (options.threads < 0 || options.threads > 1024)
        throw Error("", "threads", "expected 0 (every core) to 1024, got " + std::to_string(options.threads));
    if (options.max_depth < -1 || options.max_depth > 16)
        throw Error("", "max_depth", "expected -1 (the scene's) to 16, got " + std::to_string(options.max_depth));
    // The radiance (12 bytes), the mask (4) and the displayed image (4) per pixel.
    const std::uint64_t bytes = std::uint64_t(width) * std::uint64_t(height) * 20;
    const std::uint64_t available = availablePhysicalMemory();
    if (available && bytes > available / 2)
        throw Error("", "size", "a " + std::to_string(width) + "x" + std::to_string(height) + " reference needs " +
                                    formatGib(bytes) + ", more than half of the " + formatGib(available) +
                                    " of memory available: use a smaller --size");
}

}  // namespace

TraceResult traceImage(const Scene& scene, int width, int height, const TraceOptions& options) {
    checkOptions(width, height, options);
    const auto start = std::chrono::steady_clock::now();
    const int max_depth = options.max_depth >= 0 ? options.max_depth : scene.render.max_depth;
    const int spp = options.samples_per_pixel;

    TraceResult result;
    result.radiance.width = width;
    result.radiance.height = height;
    result.radiance.rgb.assign(std::size_t(width) * std::size_t(height) * 3, 0.0f);
    result.reflection.assign(std::size_t(width) * std::size_t(height), 0.0f);

    // cameraView (src/render/view.cpp): glm::lookAt and glm::perspective. Unprojected in double:
    // inverse(P · V) is ill-conditioned in float for far / near = 1000.
    const Camera& camera = scene.camera;
    const glm::dmat4 view = glm::lookAt(glm::dvec3(camera.position), glm::dvec3(camera.target), glm::dvec3(camera.up));
    const glm::dmat4 projection = glm::perspective(glm::radians(double(camera.fov_y_deg)), double(width) / double(height),
                                                   double(camera.near), double(camera.far));
    const glm::dmat4 clip_to_world = glm::inverse(projection * view);
    const auto unproject = [&](double x, double y, double z) {
        const glm::dvec4 p = clip_to_world * glm::dvec4(x, y, z, 1.0);
        return glm::dvec3(p) / p.w;
    };
    // On the near (or far) plane clip w is the same everywhere, so the unprojected point is affine
    // in NDC: p(x, y) = p(0, 0) + x·(p(1, 0) − p(0, 0)) + y·(p(0, 1) − p(0, 0)). Three
    // unprojections a plane instead of one a sample.
    struct PlaneMap {
        glm::dvec3 origin, dx, dy;
    };
    const auto planeMap = [&](double z) {
        const glm::dvec3 o = unproject(0.0, 0.0, z);
        return PlaneMap{o, unproject(1.0, 0.0, z) - o, unproject(0.0, 1.0, z) - o};
    };
    const PlaneMap near_map = planeMap(-1.0), far_map = planeMap(1.0);
    const double ndc_per_x = 2.0 / width, ndc_per_y = 2.0 / height;

    const int tiles_x = (width + kTileSize - 1) / kTileSize, tiles_y = (height + kTileSize - 1) / kTileSize;
    const long long total_pixels = (long long)width * height;
    std::atomic<long long> rays{0}, done_pixels{0};
    std::mutex progress_mutex;

    // The arena bounds the tiles' (and Embree's build's) threads; global_control lets a request
    // above the core count have them.
    std::optional<tbb::global_control> allow_threads;
    if (options.threads > 0) allow_threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
        const EmbreeScene embree(scene);  // its BVH build runs in this arena too
        const Tracer tracer(scene, embree, max_depth);
        tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y), [&](const tbb::blocked_range<int>& range) {
            for (int tile = range.begin(); tile != range.end(); ++tile) {
                long long tile_rays = 0;
                const int x0 = (tile % tiles_x) * kTileSize, y0 = (tile / tiles_x) * kTileSize;
                const int x1 = std::min(x0 + kTileSize, width), y1 = std::min(y0 + kTileSize, height);
                for (int y = y0; y < y1; ++y) {
                    for (int x = x0; x < x1; ++x) {
                        const std::uint64_t pixel = std::uint64_t(y) * std::uint64_t(width) + std::uint64_t(x);
                        const PixelStream stream(options.seed, pixel, std::uint32_t(spp));
                        glm::vec3 sum(0.0f);
                        int reflecting = 0;
                        for (int s = 0; s < spp; ++s) {
                            SampleRng rng{&stream, std::uint64_t(s)};
                            const glm::vec2 offset = rng.next2();  // stratified over the pixel
                            // Row 0 at the top: NDC y grows upwards.
                            const double ndc_x = (x + double(offset.x)) * ndc_per_x - 1.0;
                            const double ndc_y = 1.0 - (y + double(offset.y)) * ndc_per_y;
                            const glm::dvec3 near_point = near_map.origin + ndc_x * near_map.dx + ndc_y * near_map.dy;
                            const glm::dvec3 far_point = far_map.origin + ndc_x * far_map.dx + ndc_y * far_map.dy;
                            const glm::dvec3 span = far_point - near_point;
                            const double length = glm::length(span);
                            // From the near plane to the far plane, as the depth range clips.
                            bool reflection = false;
                            const glm::vec3 value =
                                tracer.radiance(glm::vec3(near_point), glm::vec3(span * (1.0 / length)), 0.0f,
                                                float(length), 0, /*path_weight=*/1.0f, rng, tile_rays, &reflection);
                            // A NaN or infinity from a degenerate triangle must not spoil the pixel.
                            if (std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z)) sum += value;
                            reflecting += reflection ? 1 : 0;
                        }
                        const glm::vec3 mean = sum / float(spp);  // the box filter
                        for (int c = 0; c < 3; ++c) result.radiance.rgb[pixel * 3 + std::size_t(c)] = mean[c];
                        result.reflection[pixel] = float(reflecting) / float(spp);
                    }
                }
                rays += tile_rays;
                const long long done = done_pixels += (long long)(x1 - x0) * (y1 - y0);
                if (options.progress) {
                    const std::lock_guard<std::mutex> lock(progress_mutex);
                    options.progress(done, total_pixels);
                }
            }
        });
    });

    result.rays = rays.load();
    result.threads = arena.max_concurrency();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

Image displayImage(const HdrImage& radiance) {
    Image image;
    image.width = radiance.width;
    image.height = radiance.height;
    const std::size_t pixels = std::size_t(radiance.width) * std::size_t(radiance.height);
    image.rgba.resize(pixels * 4);
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::u8vec3 display =
            toDisplayBytes(glm::vec3(radiance.rgb[i * 3], radiance.rgb[i * 3 + 1], radiance.rgb[i * 3 + 2]));
        for (int c = 0; c < 3; ++c) image.rgba[i * 4 + std::size_t(c)] = display[c];
        image.rgba[i * 4 + 3] = 255;
    }
    return image;
}

}  // namespace speculum
