// The scene model: what a scene file describes, with its meshes and textures loaded.
// Plain data with no GL, so that programs can build or edit a scene before rendering it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "speculum/geometry.hpp"
#include "speculum/image.hpp"
#include "speculum/options.hpp"

namespace speculum {

// Right-handed, y up; a glm::lookAt view and a glm::perspective projection.
struct Camera {
    glm::vec3 position{0.0f, 1.5f, 5.0f};
    glm::vec3 target{0.0f, 0.5f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 50.0f;  // vertical field of view
    float near = 0.1f;
    float far = 100.0f;
};

enum class LightType { Point, Directional, Spot };

// Punctual lights as KHR_lights_punctual defines them. Point and spot lights fall off as the
// inverse square of distance, `intensity` their luminous intensity (candela: colour × intensity
// is the radiance they give one unit away, facing them); a directional light's intensity is the
// illuminance it gives a surface facing it (lux).
struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};                   // point and spot lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};     // directional and spot lights: where the light travels (unit)
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;                         // point and spot: 0 is unlimited, else light ends there
    float inner_cone_deg = 0.0f;                // spot: full intensity inside this angle from `direction`
    float outer_cone_deg = 45.0f;               // spot: no light past it (0 <= inner < outer <= 90)
    bool cast_shadows = true;                   // with render.shadows: a shadow map of its own

    // KHR_lights_punctual's cone as a linear ramp of the cosine to the axis: (scale, offset) with
    // the light's share clamp(cos · scale + offset, 0, 1)², 1 everywhere for point lights.
    glm::vec2 coneScaleOffset() const;
    bool positional() const { return type != LightType::Directional; }
};

// Where a texture is looked up: KHR_texture_transform's T · R · S applied to (u, v, 1) of the
// coordinate set that the glTF textureInfo's texCoord (or the extension's) names.
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;  // radians
    glm::vec2 scale{1.0f};
    int tex_coord = 0;      // 0: TEXCOORD_0 (Vertex::uv), 1: TEXCOORD_1 (Vertex::uv1)
    glm::mat3 matrix() const;
    bool operator==(const TextureTransform&) const = default;
};

// glTF 2.0 §3.8.4 samplers: how coordinates past 0..1 wrap, and how texels are filtered. The
// defaults are glTF's wrapping (REPEAT) and, where a file leaves the filters undefined,
// trilinear filtering (what three.js and gltfio choose).
enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear };
struct TextureSampler {
    TextureWrap wrap_s = TextureWrap::Repeat;  // along u
    TextureWrap wrap_t = TextureWrap::Repeat;  // along v
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureFilter min_filter = TextureFilter::Linear;     // within a level
    bool mipmaps = true;                                  // minification reads a mipmap chain
    TextureFilter mipmap_filter = TextureFilter::Linear;  // between its levels
    bool operator==(const TextureSampler&) const = default;
};

// glTF 2.0 §3.9.4 alphaMode: the alpha of base colour × texture × vertex colour is ignored
// (Opaque), cuts the surface below alpha_cutoff (Mask), or blends it over what lies behind
// (Blend: drawn after opaque geometry, back to front, without depth writes).
enum class AlphaMode { Opaque, Mask, Blend };

// glTF 2.0 metallic-roughness.
struct Material {
    glm::vec3 color{0.8f};
    float metallic = 0.0f;
    float roughness = 0.5f;
    glm::vec3 emissive{0.0f};
    bool unlit = false;          // write `color` exactly: no lighting, no tone mapping
    bool double_sided = false;   // draw back faces too
    int base_color_texture = -1;          // index into Scene::textures (sRGB)
    int metallic_roughness_texture = -1;  // glTF: roughness in G, metallic in B (linear)
    int normal_texture = -1;              // tangent-space normal map (linear), glTF 2.0 §3.9.3
    float normal_scale = 1.0f;            // glTF normalTexture.scale: scales the map's X and Y
    glm::vec2 uv_scale{1.0f};             // texture coordinates multiplied by it: textures repeat
    int emissive_texture = -1;            // sRGB, multiplies `emissive` (glTF 2.0 §3.9.5)
    int occlusion_texture = -1;           // ambient occlusion in R (linear), glTF 2.0 §3.9.4
    float occlusion_strength = 1.0f;      // glTF occlusionTexture.strength: mix(1, ao, strength)
    float alpha = 1.0f;                   // baseColorFactor's alpha
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;            // Mask: drawn where alpha ≥ cutoff
    float ior = 1.5f;                     // KHR_materials_ior: F0 = ((ior − 1) / (ior + 1))² = 0.04
    float specular = 1.0f;                // KHR_materials_specular specularFactor: scales F0 and F90
    glm::vec3 specular_color{1.0f};       // KHR_materials_specular specularColorFactor: tints F0
    int specular_texture = -1;            // its specularTexture: A scales `specular` (linear)
    int specular_color_texture = -1;      // its specularColorTexture: RGB scales specular_color (sRGB)
    // KHR_materials_clearcoat: a second, GGX layer over the base (F0 0.04, the surface's normal
    // before the base's normal map, or its own map), which attenuates the base by
    // 1 − clearcoat · Fc. Its textures (linear): clearcoatTexture's R scales `clearcoat`,
    // clearcoatRoughnessTexture's G scales `clearcoat_roughness`, clearcoatNormalTexture is the
    // coat's tangent-space normal map (X and Y scaled by clearcoat_normal_scale).
    float clearcoat = 0.0f;
    float clearcoat_roughness = 0.0f;
    int clearcoat_texture = -1;
    int clearcoat_roughness_texture = -1;
    int clearcoat_normal_texture = -1;
    float clearcoat_normal_scale = 1.0f;
    // A dielectric's Fresnel reflectance at normal incidence and at grazing angles (F90), before
    // metallic mixes them with the base colour and 1 (KHR_materials_specular's appendix).
    glm::vec3 dielectricF0() const { return dielectricF0(specular, specular_color); }
    float dielectricF90() const { return specular; }
    // The same where specularTexture and specularColorTexture have scaled the factors.
    glm::vec3 dielectricF0(float specular_here, glm::vec3 specular_color_here) const;
    float iorF0() const;  // ((ior − 1) / (ior + 1))²: KHR_materials_ior's F0 before specular
    // Each texture's coordinate set and KHR_texture_transform (after uv_scale).
    TextureTransform base_color_uv, metallic_roughness_uv, normal_uv, emissive_uv, occlusion_uv;
    TextureTransform clearcoat_uv, clearcoat_roughness_uv, clearcoat_normal_uv, specular_uv, specular_color_uv;
    bool operator==(const Material&) const = default;
};

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    // xyz: the direction of increasing u; w: the bitangent's sign, glTF's convention:
    // bitangent = cross(normal, tangent.xyz) * w.
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
    glm::vec2 uv1{0.0f};           // glTF TEXCOORD_1
    glm::u8vec4 color{255};        // glTF COLOR_0 or OBJ vertex colours, linear: multiplies the base colour
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise front faces
    Aabb bounds;
};

enum class EnvironmentKind {
    Color,     // a uniform colour
    Cubemap,   // six LDR images, +X −X +Y −Y +Z −Z, display-referred (shown exactly as stored)
    Equirect,  // an equirectangular HDR panorama, linear radiance
};

// What surrounds the scene: drawn as the background and reflected by every surface.
struct Environment {
    EnvironmentKind kind = EnvironmentKind::Color;
    glm::vec3 color{0.05f, 0.05f, 0.07f};  // Color: background, written exactly as given
    std::vector<Image> faces;              // Cubemap: the six faces, square, of one size
    HdrImage equirect;                     // Equirect
};

// How a planar mirror's reflection reaches its surface.
enum class MirrorMethod {
    Stencil,  // drawn in place, inside the mirror's stencil level (Kilgard): exact, cannot blur
    Texture,  // drawn into an offscreen texture that the surface samples: can blur and bend
};

// How a rough texture mirror's reflection is blurred.
enum class MirrorBlur {
    Distance,  // by each point's distance to the plane: sharp at contact, blurred with height
    Uniform,   // one radius everywhere, the distance blur's average (what most engines do)
};

struct Mirror {
    float reflectivity = 0.85f;  // share of the reflection in the blend
    glm::vec3 tint{1.0f};
    bool two_sided = false;      // reflect on the back too
    bool fresnel = false;        // Schlick: reflectivity grows towards grazing angles
    Plane local_plane;           // the geometry's plane in object space, found at load
    MirrorMethod method = MirrorMethod::Stencil;
    // Texture mirrors only:
    float resolution_scale = 1.0f;  // the reflection's pixels per screen pixel, (0, 1]
    float roughness = 0.0f;         // GGX roughness of the reflection's blur; 0: sharp
    MirrorBlur blur = MirrorBlur::Distance;
    float distortion = 0.0f;        // how strongly the surface's normal map bends the reflection
    float guard_band = 0.0f;        // margin rendered around the mirror's rectangle, per side, as a
                                    // share of its size: room for blurred and bent lookups
};

enum class ProbeUpdate {
    EveryFrame,  // all six faces every frame
    Once,        // at the first frame only
    RoundRobin,  // one face a frame (time slicing), all six at the first
};

// A dynamic reflection probe: the scene rendered from the object's centre into a cube map,
// which then shades the object.
struct Probe {
    int resolution = 128;  // pixels a face side
    ProbeUpdate update = ProbeUpdate::EveryFrame;
    float near = 0.05f;
    float far = 100.0f;
    // Lagarde's parallax-corrected cube map: lookups corrected against this world-space box.
    bool box_projection = false;
    Aabb box;
};

// Simple motion: a spin, and an orbit of the object's translation about a centre.
struct Animation {
    glm::vec3 rotate_deg_per_s{0.0f};
    bool orbit = false;
    glm::vec3 orbit_center{0.0f};
    glm::vec3 orbit_axis{0.0f, 1.0f, 0.0f};
    float orbit_deg_per_s = 0.0f;
    glm::vec2 normal_scroll_per_s{0.0f};  // the normal map's UV offset moves this much a second
};

// Euler angles about X then Y then Z: M = T · Rz · Ry · Rx · S.
struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotate_deg{0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 matrix() const;
};

// One drawable piece of an object: a mesh placed inside the object with its material.
struct MeshPart {
    int mesh = -1;            // index into Scene::meshes
    glm::mat4 local{1.0f};    // part to object space (glTF node transforms)
    Material material;
};

struct Object {
    std::string name;
    std::string shape;        // quad, box, sphere, mesh
    Transform transform;
    std::vector<MeshPart> parts;
    std::optional<Mirror> mirror;
    std::optional<Probe> probe;
    std::optional<Animation> animation;
    Transform rest_transform;  // the transform at time 0, which animations start from
    glm::vec2 normal_offset{0.0f};  // added to UVs of the normal map lookups now (animate())

    glm::mat4 modelMatrix() const { return transform.matrix(); }
    // The mirror plane in world space; requires `mirror`.
    Plane worldMirrorPlane() const;
};

// Whether a part's back faces are drawn: a mirror's (seen from behind it shows its base
// material) and a double-sided material's; every other back face is culled. The rasterizer and
// the reference tracer both follow this one rule.
inline bool drawsBackFaces(const Object& object, const MeshPart& part) {
    return object.mirror.has_value() || part.material.double_sided;
}

struct Scene {
    Camera camera;
    Environment environment;
    std::vector<Light> lights;
    std::vector<Object> objects;
    std::vector<Mesh> meshes;
    std::vector<Image> textures;
    // Each texture's sampler, by index into `textures`; a texture past its end has the default.
    std::vector<TextureSampler> samplers;
    RenderOptions render;
    std::string source;  // the file it came from, for messages

    // Object-space bounds of an object's parts (all parts, their local transforms applied).
    Aabb objectBounds(const Object& object) const;
    // The centre of an object's bounds in world space (where its probe sits).
    glm::vec3 worldCentre(const Object& object) const;
    const Object* find(const std::string& name) const;
    TextureSampler sampler(int texture) const {
        return texture >= 0 && std::size_t(texture) < samplers.size() ? samplers[std::size_t(texture)] : TextureSampler{};
    }
    Object* find(const std::string& name);

    // Sets every animated object's transform to its pose at `seconds` after time 0.
    void animate(double seconds);
};

}  // namespace speculum
