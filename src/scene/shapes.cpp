// Built-in shapes, the plane fit that decides whether an object can be a mirror, and building
// objects and mirrors in code.
#include "scene/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "speculum/error.hpp"

namespace speculum {

namespace {

void finish(Mesh& mesh) {
    mesh.bounds = {};
    for (const Vertex& v : mesh.vertices) mesh.bounds.extend(v.position);
    generateTangents(mesh);
}

// Any unit vector perpendicular to `n` (a unit vector, or zero: then +x).
glm::vec3 perpendicularTo(glm::vec3 n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::cross(n, axis);
    const float length = glm::length(t);
    return length > 1e-6f ? t / length : glm::vec3(1, 0, 0);
}

// A face spanned by `u` and `v` around `centre`, front face along u × v.
void addFace(Mesh& mesh, glm::vec3 centre, glm::vec3 u, glm::vec3 v) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    mesh.vertices.push_back({centre - u - v, n, {0, 0}});
    mesh.vertices.push_back({centre + u - v, n, {1, 0}});
    mesh.vertices.push_back({centre + u + v, n, {1, 1}});
    mesh.vertices.push_back({centre - u + v, n, {0, 1}});
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

}  // namespace

void generateTangents(Mesh& mesh) {
    // Lengyel 2001: on a triangle, e1 = Δu1·T + Δv1·B and e2 = Δu2·T + Δv2·B, solved for T = ∂p/∂u
    // and B = ∂p/∂v; each vertex sums those of its triangles.
    std::vector<glm::vec3> du(mesh.vertices.size(), glm::vec3(0.0f)), dv(mesh.vertices.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        if (a >= mesh.vertices.size() || b >= mesh.vertices.size() || c >= mesh.vertices.size()) continue;
        const Vertex &va = mesh.vertices[a], &vb = mesh.vertices[b], &vc = mesh.vertices[c];
        const glm::vec3 e1 = vb.position - va.position, e2 = vc.position - va.position;
        const glm::vec2 t1 = vb.uv - va.uv, t2 = vc.uv - va.uv;
        const float det = t1.x * t2.y - t2.x * t1.y;
        // No UV area (or not finite): the triangle says nothing about the tangent.
        if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * t2.y - e2 * t1.y) * r;
        const glm::vec3 tdir = (e2 * t1.x - e1 * t2.x) * r;
        if (!std::isfinite(glm::dot(sdir, sdir)) || !std::isfinite(glm::dot(tdir, tdir))) continue;
        for (std::uint32_t k : {a, b, c}) {
            du[k] += sdir;
            dv[k] += tdir;
        }
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        const float n_length = glm::length(v.normal);
        const glm::vec3 n = n_length > 1e-20f && std::isfinite(n_length) ? v.normal / n_length : glm::vec3(0.0f);
        // Gram-Schmidt: the part of ∂p/∂u orthogonal to the normal.
        glm::vec3 t = du[i] - n * glm::dot(n, du[i]);
        const float t_length = glm::length(t);
        const bool usable = t_length > 1e-6f * std::max(glm::length(du[i]), 1e-30f) && std::isfinite(t_length);
        t = usable ? t / t_length : perpendicularTo(n);
        // glTF's bitangent cross(n, t) · w runs up the image, along −∂p/∂v.
        const float w = glm::dot(glm::cross(n, t), -dv[i]) < 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
}

Mesh makeQuad(glm::vec2 size) {
    Mesh mesh;
    addFace(mesh, {0, 0, 0}, {size.x / 2, 0, 0}, {0, size.y / 2, 0});
    finish(mesh);
    return mesh;
}

Mesh makeBox(glm::vec3 size) {
    const glm::vec3 h = size / 2.0f;
    Mesh mesh;
    addFace(mesh, {h.x, 0, 0}, {0, 0, -h.z}, {0, h.y, 0});
    addFace(mesh, {-h.x, 0, 0}, {0, 0, h.z}, {0, h.y, 0});
    addFace(mesh, {0, h.y, 0}, {h.x, 0, 0}, {0, 0, -h.z});
    addFace(mesh, {0, -h.y, 0}, {h.x, 0, 0}, {0, 0, h.z});
    addFace(mesh, {0, 0, h.z}, {h.x, 0, 0}, {0, h.y, 0});
    addFace(mesh, {0, 0, -h.z}, {-h.x, 0, 0}, {0, h.y, 0});
    finish(mesh);
    return mesh;
}

Mesh makeSphere(float radius, int segments, int rings) {
    Mesh mesh;
    const float pi = glm::pi<float>();
    for (int r = 0; r <= rings; ++r) {
        const float theta = pi * static_cast<float>(r) / static_cast<float>(rings);  // from +y down
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                              -std::sin(theta) * std::sin(phi)};
            mesh.vertices.push_back({radius * n, n,
                                     {static_cast<float>(s) / static_cast<float>(segments),
                                      1.0f - static_cast<float>(r) / static_cast<float>(rings)}});
        }
    }
    const auto stride = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
            const std::uint32_t a = r * stride + s, b = a + stride;
            // Counter-clockwise seen from outside; the triangle that would collapse onto a pole
            // is left out.
            if (r != 0) for (std::uint32_t i : {a, b, a + 1}) mesh.indices.push_back(i);
            if (r + 1 != static_cast<std::uint32_t>(rings)) for (std::uint32_t i : {a + 1, b, b + 1}) mesh.indices.push_back(i);
        }
    }
    finish(mesh);
    return mesh;
}

std::optional<Plane> fitPlane(const Scene& scene, const Object& object, PlaneFitFailure* why) {
    // The normal: the area-weighted sum of the front-face normals (robust for any triangulation);
    // the point: the centroid of the vertices. Then every vertex must lie on that plane.
    glm::vec3 normal_sum{0.0f};
    float area_sum = 0.0f;  // twice the total area, to tell degenerate geometry from closed shapes
    glm::vec3 centroid{0.0f};
    std::size_t vertex_count = 0;
    Aabb box;
    for (const MeshPart& part : object.parts) {
        const Mesh& mesh = scene.meshes.at(part.mesh);
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = glm::vec3(part.local * glm::vec4(mesh.vertices[mesh.indices[i + k]].position, 1.0f));
            const glm::vec3 area = glm::cross(p[1] - p[0], p[2] - p[0]);
            area_sum += glm::length(area);
            // Part transforms with negative determinant flip the winding and so the front face.
            normal_sum += glm::determinant(glm::mat3(part.local)) < 0 ? -area : area;
        }
        for (const Vertex& v : mesh.vertices) {
            const glm::vec3 p = glm::vec3(part.local * glm::vec4(v.position, 1.0f));
            centroid += p;
            box.extend(p);
            ++vertex_count;
        }
    }
    const float extent = box.empty() ? 0.0f : glm::length(box.max - box.min);
    const auto failed = [why](PlaneFitFailure reason) {
        if (why) *why = reason;
        return std::nullopt;
    };
    const float negligible_area = 1e-12f * std::max(extent * extent, 1e-30f);
    if (vertex_count == 0 || !(area_sum > negligible_area)) return failed(PlaneFitFailure::NoArea);
    // Normals that cancel (a box, a sphere) have area but no one facing.
    if (!(glm::length(normal_sum) > negligible_area)) return failed(PlaneFitFailure::NotPlanar);
    Plane plane{centroid / static_cast<float>(vertex_count), glm::normalize(normal_sum)};
    const float tolerance = 1e-4f * extent;
    for (const MeshPart& part : object.parts)
        for (const Vertex& v : scene.meshes.at(part.mesh).vertices)
            if (!(std::abs(plane.signedDistance(glm::vec3(part.local * glm::vec4(v.position, 1.0f)))) <= tolerance))
                return failed(PlaneFitFailure::NotPlanar);
    return plane;
}

}  // namespace speculum

namespace speculum {

Object& addObject(Scene& scene, std::string name, Mesh mesh, const Material& material,
                  const Transform& transform) {
    scene.meshes.push_back(std::move(mesh));
    Object object;
    object.name = std::move(name);
    object.shape = "mesh";  // built in code: the loader's shape names do not apply
    object.transform = transform;
    object.rest_transform = transform;
    MeshPart part;
    part.mesh = static_cast<int>(scene.meshes.size() - 1);
    part.material = material;
    object.parts.push_back(part);
    scene.objects.push_back(std::move(object));
    return scene.objects.back();
}

void makeMirror(const Scene& scene, Object& object, Mirror mirror) {
    PlaneFitFailure why{};
    const std::optional<Plane> plane = fitPlane(scene, object, &why);
    // Same wording as the scene loader's, without a file and a key to name.
    if (!plane && why == PlaneFitFailure::NoArea)
        throw Error("", "", "mirror '" + object.name +
                                "' is degenerate (its geometry has zero area): a mirror needs flat "
                                "geometry with an area");
    if (!plane)
        throw Error("", "", "mirror '" + object.name +
                                "' is not planar: a mirror needs flat geometry, a quad or a mesh "
                                "whose triangles all lie in one plane");
    mirror.local_plane = *plane;
    object.mirror = mirror;
}

}  // namespace speculum
