// Embree device and scene for the reference tracer (see embree_scene.hpp).
#include "trace/embree_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "speculum/error.hpp"
#include "trace/environment.hpp"

namespace speculum::trace {

namespace {

// Back faces of culled parts are invisible, as GL_CULL_FACE makes them: reject such hits. The
// front face is counter-clockwise (glFrontFace(GL_CCW)); Embree's Ng is (v1 − v0) × (v2 − v0),
// so a front-face hit has dot(Ng, ray direction) < 0 (the other way round where det(M) < 0).
void cullBackFaces(const RTCFilterFunctionNArguments* args) {
    const auto* part = static_cast<const WorldPart*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const glm::vec3 ng{RTCHitN_Ng_x(args->hit, args->N, i), RTCHitN_Ng_y(args->hit, args->N, i),
                           RTCHitN_Ng_z(args->hit, args->N, i)};
        const glm::vec3 d{RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                          RTCRayN_dir_z(args->ray, args->N, i)};
        if (!part->frontFacing(ng, d)) args->valid[i] = 0;
    }
}

// Shadow rays (rtcOccluded1) see both faces of every part, as the shadow maps' casters are drawn
// without culling, and pass through unlit parts, which cast no shadow (render/shadow_maps.cpp).
void castNoShadow(const RTCFilterFunctionNArguments* args) {
    for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

// Shadow rays pass through MASK parts where their alpha is below the cutoff, and through BLEND
// parts where it is below ½, as the alpha-tested shadow casters do (render/shadow_maps.cpp).
void alphaTestedShadow(const RTCFilterFunctionNArguments* args) {
    const auto* part = static_cast<const WorldPart*>(args->geometryUserPtr);
    const Material& m = *part->material;
    const float cutoff = m.alpha_mode == AlphaMode::Blend ? 0.5f : m.alpha_cutoff;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
        if (part->alpha(RTCHitN_primID(args->hit, args->N, i), u, v) < cutoff) args->valid[i] = 0;
    }
}

// Embree reports errors through this callback; the last message is kept for check().
void onDeviceError(void* user, RTCError, const char* message) {
    *static_cast<std::string*>(user) = message ? message : "unknown Embree error";
}

}  // namespace

void EmbreeScene::check(const char* what) const {
    const RTCError code = rtcGetDeviceError(device_);
    if (code != RTC_ERROR_NONE)
        throw Error("", "", std::string("Embree could not ") + what + ": " + last_error_);
}

EmbreeScene::EmbreeScene(const Scene& scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw Error("", "", "Embree could not create a device (rtcNewDevice)");
    rtcSetDeviceErrorFunction(device_, onDeviceError, &last_error_);
    try {
        scene_ = rtcNewScene(device_);
        check("create a scene");
        rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_NONE);
        rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            const Object& object = scene.objects[o];
            const glm::mat4 model = object.modelMatrix();
            for (std::size_t p = 0; p < object.parts.size(); ++p) {
                const MeshPart& mesh_part = object.parts[p];
                const Mesh& mesh = scene.meshes.at(std::size_t(mesh_part.mesh));
                if (mesh.indices.size() < 3 || mesh.vertices.empty()) continue;
                auto part = std::make_unique<WorldPart>();
                part->object = int(o);
                part->part = int(p);
                part->indices = mesh.indices.data();
                part->vertices = mesh.vertices.data();
                part->back_faces_visible = drawsBackFaces(object, mesh_part);
                part->casts_shadows = !mesh_part.material.unlit;
                part->material = &mesh_part.material;
                part->scene = &scene;
                // A mirror's surface is opaque (mesh.frag); so is its shadow.
                const bool alpha_tested = mesh_part.material.alpha_mode != AlphaMode::Opaque && !object.mirror;
                // Positions by M, normals by the inverse transpose of its 3×3 part (mesh.vert).
                const glm::mat4 m = model * mesh_part.local;
                const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
                part->reverses_winding = glm::determinant(glm::mat3(m)) < 0.0f;
                part->normals.reserve(mesh.vertices.size());
                part->uvs.reserve(mesh.vertices.size());
                part->tangents.reserve(mesh.vertices.size());
                const glm::mat3 tangent_matrix(m);
                const float handedness = part->reverses_winding ? -1.0f : 1.0f;
                for (const Vertex& vertex : mesh.vertices) {
                    part->normals.push_back(normal_matrix * vertex.normal);
                    part->uvs.push_back(vertex.uv);
                    part->tangents.push_back(glm::vec4(tangent_matrix * glm::vec3(vertex.tangent), handedness * vertex.tangent.w));
                }

                RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
                check("create a triangle geometry");
                auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
                    geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
                auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
                    geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.indices.size() / 3));
                if (!vertices || !indices) {
                    rtcReleaseGeometry(geometry);
                    check("allocate a geometry buffer");
                    throw Error("", "", "Embree could not allocate a geometry buffer");
                }
                for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
                    const glm::vec3 position{m * glm::vec4(mesh.vertices[i].position, 1.0f)};
                    for (int c = 0; c < 3; ++c) vertices[3 * i + std::size_t(c)] = position[c];
                }
                std::copy(mesh.indices.begin(), mesh.indices.begin() + std::ptrdiff_t(mesh.indices.size() / 3 * 3), indices);
                rtcSetGeometryUserData(geometry, part.get());
                if (!part->back_faces_visible) rtcSetGeometryIntersectFilterFunction(geometry, cullBackFaces);
                if (!part->casts_shadows) rtcSetGeometryOccludedFilterFunction(geometry, castNoShadow);
                else if (alpha_tested) rtcSetGeometryOccludedFilterFunction(geometry, alphaTestedShadow);
                rtcCommitGeometry(geometry);
                const unsigned id = rtcAttachGeometry(scene_, geometry);
                rtcReleaseGeometry(geometry);
                check("add a geometry");
                if (id != parts_.size()) throw Error("", "", "Embree gave geometry ids out of order");
                parts_.push_back(std::move(part));
            }
        }
        rtcCommitScene(scene_);
        check("build the scene's BVH");
    } catch (...) {
        if (scene_) rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
        throw;
    }
}

float WorldPart::alpha(std::uint32_t triangle, float u, float v) const {
    const std::uint32_t i0 = indices[3 * triangle], i1 = indices[3 * triangle + 1], i2 = indices[3 * triangle + 2];
    const float w0 = 1.0f - u - v;
    const Vertex &a = vertices[i0], &b = vertices[i1], &c = vertices[i2];
    // As GL interpolates the normalised bytes: each converted to 0..1 first.
    float result = material->alpha * (w0 * float(a.color.a) + u * float(b.color.a) + v * float(c.color.a)) / 255.0f;
    const int t = material->base_color_texture;
    if (t >= 0) {
        const glm::vec2 uv = (w0 * a.uv + u * b.uv + v * c.uv) * material->uv_scale;
        const glm::vec2 uv1 = (w0 * a.uv1 + u * b.uv1 + v * c.uv1) * material->uv_scale;
        result *= textureAlpha8(scene->textures[std::size_t(t)], textureUv(uv, uv1, material->base_color_uv), scene->sampler(t));
    }
    return result;
}

EmbreeScene::~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

bool EmbreeScene::intersect(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far, Hit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit ray_hit;
    ray_hit.ray.org_x = origin.x;
    ray_hit.ray.org_y = origin.y;
    ray_hit.ray.org_z = origin.z;
    ray_hit.ray.dir_x = direction.x;
    ray_hit.ray.dir_y = direction.y;
    ray_hit.ray.dir_z = direction.z;
    ray_hit.ray.tnear = t_near;
    ray_hit.ray.tfar = t_far;
    ray_hit.ray.time = 0.0f;
    ray_hit.ray.mask = ~0u;
    ray_hit.ray.id = 0;
    ray_hit.ray.flags = 0;
    ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &ray_hit);
    if (ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    hit.t = ray_hit.ray.tfar;
    hit.part = parts_[ray_hit.hit.geomID].get();
    hit.triangle = ray_hit.hit.primID;
    hit.u = ray_hit.hit.u;
    hit.geometric_normal = {ray_hit.hit.Ng_x, ray_hit.hit.Ng_y, ray_hit.hit.Ng_z};
    hit.v = ray_hit.hit.v;
    return true;
}

bool EmbreeScene::occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray;
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = t_near;
    ray.tfar = t_far;
    ray.time = 0.0f;
    ray.mask = ~0u;
    ray.id = 0;
    ray.flags = 0;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to −inf when anything is hit
}

}  // namespace speculum::trace
