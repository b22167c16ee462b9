// The scene's triangles in world space for the reference tracer: one Embree triangle geometry
// per mesh part (exactly the triangles the rasterizer draws, placed by object.modelMatrix() ·
// part.local as worldTriangles() does), owned by move-only RAII handles.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum::trace {

// One part's geometry in world space, what shading needs after a hit.
struct WorldPart {
    int object = -1;
    int part = -1;
    std::vector<glm::vec3> normals;  // by the inverse transpose of the model matrix, unnormalised
    std::vector<glm::vec2> uvs;
    // By M's 3×3 part (a tangent lies in the surface); w: the bitangent's sign, flipped where
    // det(M) < 0, as mesh.vert does.
    std::vector<glm::vec4> tangents;
    const Vertex* vertices = nullptr;  // the mesh's, for what stays in object space (uv1, colour)
    const std::uint32_t* indices = nullptr;  // the mesh's, three per triangle
    bool back_faces_visible = true;  // drawsBackFaces (scene.hpp), as the rasterizer culls
    bool casts_shadows = true;       // unlit parts cast none
    const Material* material = nullptr;
    const Scene* scene = nullptr;    // for its textures
    // det(M) < 0: world-space winding is reversed, and the rasterizer turns its front face to
    // clockwise for such draws (draw_context.cpp), so the object-space front stays the front.
    bool reverses_winding = false;

    // mesh.frag's alpha at barycentrics (u, v) of `triangle`: baseColorFactor's × the vertex
    // colour's × the base colour texture's (glTF 2.0 §3.9.4).
    float alpha(std::uint32_t triangle, float u, float v) const;

    // Whether a hit with Embree's Ng seen along direction d is on the part's front face.
    bool frontFacing(glm::vec3 ng, glm::vec3 d) const { return (glm::dot(ng, d) < 0.0f) != reverses_winding; }
};

struct Hit {
    float t = 0.0f;
    const WorldPart* part = nullptr;
    std::uint32_t triangle = 0;
    float u = 0.0f, v = 0.0f;  // Embree's barycentrics: p = (1 − u − v) v0 + u v1 + v v2
    glm::vec3 geometric_normal{0.0f};  // (v1 − v0) × (v2 − v0), unnormalised
};

class EmbreeScene {
public:
    // Throws speculum::Error when Embree fails (the device's message included).
    explicit EmbreeScene(const Scene& scene);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // The closest visible hit of the ray o + t·d with t in (t_near, t_far); false on a miss.
    bool intersect(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far, Hit& hit) const;
    // Whether anything that casts shadows lies on o + t·d, t in (t_near, t_far), either face.
    bool occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const;

private:
    void check(const char* what) const;

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::vector<std::unique_ptr<WorldPart>> parts_;  // indexed by Embree geometry id
    std::string last_error_;  // the device's last message (its error callback writes it)
};

}  // namespace speculum::trace
