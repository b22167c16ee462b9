// The scene model's derived quantities: transforms, mirror planes, bounds.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math/plane.hpp"
#include "speculum/scene.hpp"
#include "util/assert.hpp"

namespace speculum {

float Material::iorF0() const {
    // Fresnel's reflectance at normal incidence from air: ((ior − 1) / (ior + 1))².
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

glm::vec3 Material::dielectricF0(float specular_here, glm::vec3 specular_color_here) const {
    // KHR_materials_specular: min(f0_ior · specularColor, 1) · specular.
    return glm::min(glm::vec3(iorF0()) * specular_color_here, glm::vec3(1.0f)) * specular_here;
}

glm::mat3 TextureTransform::matrix() const {
    // KHR_texture_transform's T · R · S, its matrices written row by row there: R's first row is
    // (cos, sin, 0), so u' = cos·u + sin·v and v' = −sin·u + cos·v before the offset.
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);  // columns
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 k(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * k;
}

glm::mat4 Transform::matrix() const {
    // M = T · Rz · Ry · Rx · S (rotation about X first). A zero angle's rotation is the identity:
    // skipped, since most objects have one or none and the renderer asks for M per draw.
    const glm::vec3 r = glm::radians(rotate_deg);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    if (r.z != 0.0f) m = glm::rotate(m, r.z, {0, 0, 1});
    if (r.y != 0.0f) m = glm::rotate(m, r.y, {0, 1, 0});
    if (r.x != 0.0f) m = glm::rotate(m, r.x, {1, 0, 0});
    return glm::scale(m, scale);
}

glm::vec2 Light::coneScaleOffset() const {
    if (type != LightType::Spot) return {0.0f, 1.0f};
    // KHR_lights_punctual, "Inner and Outer Cone Angles": scale = 1 / max(0.001, cos inner − cos outer).
    const float cos_outer = std::cos(glm::radians(outer_cone_deg));
    const float cos_inner = std::cos(glm::radians(inner_cone_deg));
    const float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
    return {scale, -cos_outer * scale};
}

Plane Object::worldMirrorPlane() const {
    SPECULUM_ASSERT(mirror.has_value(), "worldMirrorPlane() of an object that is not a mirror");
    return transformPlane(mirror.value().local_plane, modelMatrix());
}

Aabb Scene::objectBounds(const Object& object) const {
    Aabb box;
    for (const MeshPart& part : object.parts) {
        const Aabb& b = meshes.at(part.mesh).bounds;
        if (b.empty()) continue;
        for (int c = 0; c < 8; ++c) box.extend(glm::vec3(part.local * glm::vec4(b.corner(c), 1.0f)));
    }
    return box;
}

glm::vec3 Scene::worldCentre(const Object& object) const {
    const Aabb box = objectBounds(object);
    const glm::vec3 local = box.empty() ? glm::vec3(0.0f) : 0.5f * (box.min + box.max);
    return glm::vec3(object.modelMatrix() * glm::vec4(local, 1.0f));
}

const Object* Scene::find(const std::string& name) const {
    for (const Object& o : objects)
        if (o.name == name) return &o;
    return nullptr;
}

Object* Scene::find(const std::string& name) {
    for (Object& o : objects)
        if (o.name == name) return &o;
    return nullptr;
}

void Scene::animate(double seconds) {
    const float t = static_cast<float>(seconds);
    for (Object& o : objects) {
        if (!o.animation) continue;
        const Animation& a = *o.animation;
        o.transform = o.rest_transform;
        o.transform.rotate_deg += a.rotate_deg_per_s * t;
        if (a.orbit) {
            // Rodrigues: the offset from the centre turned about the axis.
            const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(a.orbit_deg_per_s * t),
                                               glm::normalize(a.orbit_axis));
            o.transform.translate =
                a.orbit_center + glm::vec3(turn * glm::vec4(o.rest_transform.translate - a.orbit_center, 0.0f));
        }
        // Wrapped into [0, 1): the map tiles, and a small offset keeps float precision over hours.
        const glm::dvec2 scrolled = glm::dvec2(a.normal_scroll_per_s) * seconds;
        o.normal_offset = glm::vec2(scrolled - glm::floor(scrolled));
    }
}

}  // namespace speculum
