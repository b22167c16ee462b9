// Per-view uniforms and the one draw routine that every pass uses.
#include "render/draw_context.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <span>
#include <vector>

#include "render/frame_plan.hpp"

#include "shaders/common.glsl"
#include "gl/state.hpp"

namespace speculum {

void ViewUniforms::beginFrame() {
    if (!buffer_) alignment_ = gl::getInteger(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT);
    next_ = 0;
}

namespace {

gpu::ViewBlock viewBlock(const View& view, const Scene& scene, const RenderOptions& options) {
    gpu::ViewBlock block{};
    block.view_projection = view.projection * view.view;
    block.reflection = view.reflection;
    block.inverse_reflection = glm::inverse(view.reflection);
    block.sky_from_clip = view.skyFromClip();
    block.eye_position = glm::vec4(view.eye, 1.0f);
    block.ambient = glm::vec4(scene.environment.color, 0.0f);
    const std::vector<glm::vec4> planes = view.clipDistancePlanes();
    const int plane_count = view.clipPlaneCount();
    for (int i = 0; i < plane_count; ++i) block.clip_planes[i] = planes[i];
    // The mirror world is lit by the mirrored lights (R·L); without them it is lit from the
    // wrong side, the textbook's mistake.
    const glm::mat4 light_transform = options.reflect_lights ? view.reflection : glm::mat4(1.0f);
    const int light_count = std::min<int>(static_cast<int>(scene.lights.size()), gpu::kMaxLights);
    for (int i = 0; i < light_count; ++i) {
        const Light& l = scene.lights[i];
        block.light_position[i] = l.positional() ? light_transform * glm::vec4(l.position, 1.0f)
                                                 : glm::vec4(glm::mat3(light_transform) * -l.direction, 0.0f);
        block.light_color[i] = glm::vec4(l.color * l.intensity, 0.0f);
        block.light_spot[i] = glm::vec4(glm::mat3(light_transform) * l.direction, l.range);
        block.light_cone[i] = glm::vec4(l.coneScaleOffset(), 0.0f, 0.0f);
    }
    return block;
}

}  // namespace

GLint ViewUniforms::stride() const {
    return (static_cast<GLint>(sizeof(gpu::ViewBlock)) + alignment_ - 1) / alignment_ * alignment_;
}

int ViewUniforms::reserve(int count) {
    if (next_ + count > capacity_) {
        // Grow (rare): a new buffer, so that slots already bound to queued draws stay intact.
        capacity_ = std::max({64, capacity_ * 2, count});
        buffer_ = gl::Buffer::create();
        buffer_.allocateDynamic(std::size_t(stride()) * std::size_t(capacity_));
        next_ = 0;
    } else if (next_ == 0) {
        // A new frame: orphan the storage instead of waiting for last frame's draws.
        buffer_.allocateDynamic(std::size_t(stride()) * std::size_t(capacity_));
    }
    const int first = next_;
    next_ += count;
    return first;
}

void ViewUniforms::bindSlot(int slot) const {
    buffer_.bindUniformRange(gpu::kViewBlockBinding, std::size_t(stride()) * std::size_t(slot), sizeof(gpu::ViewBlock));
}

int ViewUniforms::writePlan(const FramePlan& plan, const Scene& scene, const RenderOptions& options) {
    const int count = static_cast<int>(plan.nodes.size());
    const int first = reserve(count);
    std::vector<std::uint8_t> bytes(std::size_t(stride()) * std::size_t(count));
    for (int i = 0; i < count; ++i) {
        const gpu::ViewBlock block = viewBlock(plan.nodes[static_cast<std::size_t>(i)].view, scene, options);
        std::memcpy(bytes.data() + std::size_t(stride()) * std::size_t(i), &block, sizeof block);
    }
    buffer_.write(std::size_t(stride()) * std::size_t(first), bytes.size(), bytes.data());
    return first;
}

void ViewUniforms::bind(const View& view, const Scene& scene, const RenderOptions& options) {
    const int slot = reserve(1);
    const gpu::ViewBlock block = viewBlock(view, scene, options);
    buffer_.write(std::size_t(stride()) * std::size_t(slot), sizeof block, &block);
    bindSlot(slot);
}

namespace {

// The environment uniforms of `program` for an object (its variant knows the environment's kind).
void bindEnvironment(const DrawContext& ctx, const gl::Program& program, const EnvironmentSource& env) {
    program.set("u_env_radiance", env.uniform_radiance);
    program.set("u_env_max_lod", env.max_lod);
    program.set("u_env_specular", ctx.options.reflections ? 1 : 0);
    program.set("u_env_fresnel", ctx.options.fresnel ? 1 : 0);
    program.set("u_box_min", env.box.min);
    program.set("u_box_max", env.box.max);
    program.set("u_probe_position", env.probe_position);
    program.set("u_env_is_probe", env.probe ? 1 : 0);  // SSR's reflection-source view
    // Unbind for uniform environments too: a texture left bound costs every later draw on
    // software rasterisers, which set up each bound sampler per draw.
    gl::bindTextureUnit(gpu::kEnvironmentUnit, env.cube);
}

// A material's uniforms and textures. Units a variant does not read are unbound: see
// bindEnvironment.
void setMaterial(const DrawContext& ctx, const gl::Program& program, const Object& object, const Material& mat) {
    program.set("u_color", mat.color);
    program.set("u_alpha", mat.alpha);
    program.set("u_dielectric_f0", mat.dielectricF0());
    program.set("u_dielectric_f90", mat.dielectricF90());
    program.set("u_clearcoat", mat.clearcoat);
    program.set("u_clearcoat_roughness", mat.clearcoat_roughness);
    program.set("u_clearcoat_maps", (mat.clearcoat_texture >= 0 ? 1 : 0) | (mat.clearcoat_roughness_texture >= 0 ? 2 : 0) |
                                        (mat.clearcoat_normal_texture >= 0 ? 4 : 0));
    program.set("u_clearcoat_normal_scale", mat.clearcoat_normal_scale);
    program.set("u_specular_maps", (mat.specular_texture >= 0 ? 1 : 0) | (mat.specular_color_texture >= 0 ? 2 : 0));
    program.set("u_ior_f0", mat.iorF0());
    program.set("u_specular", mat.specular);
    program.set("u_specular_color", mat.specular_color);
    program.set("u_alpha_mode", static_cast<int>(mat.alpha_mode));
    program.set("u_alpha_cutoff", mat.alpha_cutoff);
    program.set("u_metallic", mat.metallic);
    program.set("u_roughness", mat.roughness);
    program.set("u_emissive", mat.emissive);
    program.set("u_normal_scale", mat.normal_scale);
    program.set("u_normal_offset", object.normal_offset);
    program.set("u_occlusion_strength", mat.occlusion_strength);
    const auto bind = [&](GLuint unit, int texture) {
        gl::bindTextureUnit(unit, texture >= 0 ? ctx.gpu.texture(texture) : 0);
    };
    bind(gpu::kBaseColorUnit, mat.base_color_texture);
    bind(gpu::kMetallicRoughnessUnit, mat.metallic_roughness_texture);
    bind(gpu::kNormalUnit, mat.normal_texture);
    bind(gpu::kEmissiveUnit, mat.emissive_texture);
    bind(gpu::kOcclusionUnit, mat.occlusion_texture);
    bind(gpu::kClearcoatUnit, mat.clearcoat_texture);
    bind(gpu::kClearcoatRoughnessUnit, mat.clearcoat_roughness_texture);
    bind(gpu::kClearcoatNormalUnit, mat.clearcoat_normal_texture);
    bind(gpu::kSpecularUnit, mat.specular_texture);
    bind(gpu::kSpecularColorUnit, mat.specular_color_texture);
    const TextureTransform* transforms[gpu::kTextureSlots] = {};
    transforms[gpu::kBaseColorSlot] = &mat.base_color_uv;
    transforms[gpu::kMetallicRoughnessSlot] = &mat.metallic_roughness_uv;
    transforms[gpu::kNormalSlot] = &mat.normal_uv;
    transforms[gpu::kEmissiveSlot] = &mat.emissive_uv;
    transforms[gpu::kOcclusionSlot] = &mat.occlusion_uv;
    transforms[gpu::kClearcoatSlot] = &mat.clearcoat_uv;
    transforms[gpu::kClearcoatRoughnessSlot] = &mat.clearcoat_roughness_uv;
    transforms[gpu::kClearcoatNormalSlot] = &mat.clearcoat_normal_uv;
    transforms[gpu::kSpecularSlot] = &mat.specular_uv;
    transforms[gpu::kSpecularColorSlot] = &mat.specular_color_uv;
    glm::mat3 uv_transform[gpu::kTextureSlots];
    int uv_set[gpu::kTextureSlots];
    for (int s = 0; s < gpu::kTextureSlots; ++s) {
        uv_transform[s] = transforms[s]->matrix();
        uv_set[s] = transforms[s]->tex_coord;
    }
    program.set("u_uv_transform[0]", std::span<const glm::mat3>(uv_transform));
    program.set("u_uv_set[0]", std::span<const int>(uv_set));
}

}  // namespace

unsigned surfaceFeatures(const Material& material, const EnvironmentSource& environment, bool vertex_colors) {
    namespace f = surface_feature;
    unsigned bits = vertex_colors ? f::kVertexColor : 0u;
    if (material.base_color_texture >= 0) bits |= f::kBaseColorMap;
    if (material.metallic_roughness_texture >= 0) bits |= f::kMetallicRoughnessMap;
    if (material.normal_texture >= 0) bits |= f::kNormalMap;
    if (material.emissive_texture >= 0) bits |= f::kEmissiveMap;
    if (material.occlusion_texture >= 0) bits |= f::kOcclusionMap;
    if (material.alpha_mode == AlphaMode::Mask) bits |= f::kAlphaMask;
    if (material.clearcoat > 0.0f) bits |= f::kClearcoat;
    if (material.unlit) bits |= f::kUnlit;
    if (environment.cube) bits |= f::kEnvironmentCube;
    if (environment.box_projection) bits |= f::kBoxProjection;
    if (material.specular_texture >= 0 || material.specular_color_texture >= 0) bits |= f::kSpecularMaps;
    return bits;
}

namespace {

// Whether a cluster of a part drawn through `model` (object to world, no reflection) may be
// seen inside `planes` (world space, inside where n·p + d ≥ 0, not normalised; `normal_lengths`
// their |n|): its sphere, scaled by the longest axis of the model matrix, is not wholly behind
// any of them.
bool sphereMayBeVisible(const MeshCluster& c, const glm::mat4& model, float scale, std::span<const glm::vec4> planes,
                        std::span<const float> normal_lengths) {
    const glm::vec3 centre = glm::vec3(model * glm::vec4(c.centre, 1.0f));
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const glm::vec4& p = planes[i];
        if (glm::dot(glm::vec3(p), centre) + p.w < -c.radius * scale * normal_lengths[i]) return false;
    }
    return true;
}

// The index runs of the `clusters` that the tests asked for keep, adjacent ones merged; the
// number of indices kept.
GLsizei visibleRuns(const std::vector<MeshCluster>& clusters, const View& view, const glm::mat4& model,
                    const glm::mat4& mirror_from_model, bool test_facing, bool test_frustum,
                    std::vector<GLsizei>& counts, std::vector<GLsizei>& firsts) {
    counts.clear();
    firsts.clear();
    const glm::mat3 m3(model);
    const float scale = std::max({glm::length(m3[0]), glm::length(m3[1]), glm::length(m3[2])});
    // The eye, the view's centre of projection (an oblique projection keeps it), in the
    // part's own space: back through the view, the mirror world, the model.
    const glm::vec3 eye = glm::vec3(glm::inverse(view.view * mirror_from_model) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    // The planes' |n|, once per draw rather than once per cluster.
    thread_local std::vector<float> normal_lengths;
    normal_lengths.clear();
    for (const glm::vec4& p : view.cull_planes) normal_lengths.push_back(glm::length(glm::vec3(p)));
    GLsizei kept = 0;
    for (const MeshCluster& c : clusters) {
        if (test_facing && facesAwayFrom(c, eye)) continue;
        if (test_frustum && !sphereMayBeVisible(c, model, scale, view.cull_planes, normal_lengths)) continue;
        const auto first = static_cast<GLsizei>(c.first_index), count = static_cast<GLsizei>(c.index_count);
        if (!counts.empty() && firsts.back() + counts.back() == first)
            counts.back() += count;
        else
            counts.push_back(count), firsts.push_back(first);
        kept += count;
    }
    return kept;
}

}  // namespace

// The model matrices and the winding of one part, then its draw.
void drawMesh(const DrawContext& ctx, const gl::Program& program, const View& view, const Object& object,
              const MeshPart& part, ClusterCulling culling) {
    // mesh.vert's matrices, multiplied once per draw rather than once per vertex.
    const glm::mat4 m = object.modelMatrix() * part.local;
    const glm::mat4 mirror_from_model = view.reflection * m;
    // mesh.vert's u_object, in one call: the normal matrix in the last one's first three
    // columns, the uv scale in its fourth.
    glm::mat4 normal_and_uv(glm::mat3(view.reflection) * glm::transpose(glm::inverse(glm::mat3(m))));
    normal_and_uv[3] = glm::vec4(part.material.uv_scale, 0.0f, 0.0f);
    const std::array<glm::mat4, 4> object_matrices{m, mirror_from_model,
                                                   view.projection * view.view * mirror_from_model, normal_and_uv};
    program.set("u_object[0]", std::span<const glm::mat4>(object_matrices));
    // Winding follows the sign of the whole transform's determinant, so a negative scale
    // inside a reflection comes out right too.
    const bool mirrored = glm::determinant(glm::mat3(view.reflection) * glm::mat3(m)) < 0.0f;
    gl::setFrontFaceClockwise(mirrored && ctx.options.flip_winding);
    const GpuMesh& mesh = ctx.gpu.mesh(part.mesh);
    // render.reflection_lod: views that only reflect (mirror levels, probe faces) draw the
    // simplified mesh, except a mirror's own, whose outline is its stencil mark's.
    const bool lod = mesh.lod_index_count > 0 && !object.mirror && (view.level > 0 || ctx.output == Output::ProbeFace);
    // The GL culls what faces away from a perspective eye only with the winding right.
    const bool test_facing = culling.back_faces && (!mirrored || ctx.options.flip_winding) &&
                             view.projection[3][3] == 0.0f;
    const std::vector<MeshCluster>& clusters = lod ? mesh.lod_clusters : mesh.clusters;
    const GLsizei count = lod ? mesh.lod_index_count : mesh.index_count;
    if ((test_facing || culling.frustum) && !clusters.empty()) {
        thread_local std::vector<GLsizei> counts, firsts;
        thread_local std::vector<GLint> base_vertices;
        const GLsizei kept =
            visibleRuns(clusters, view, m, mirror_from_model, test_facing, culling.frustum, counts, firsts);
        for (GLsizei& first : firsts) first += mesh.first_index;
        base_vertices.assign(counts.size(), mesh.base_vertex);
        gl::drawIndexedTriangleRuns(ctx.gpu.vertexArray(), counts, firsts, base_vertices);
        ctx.stats.draw_calls += counts.empty() ? 0 : 1;
        ctx.stats.triangles += kept / 3;
        ctx.stats.culled_triangles += (count - kept) / 3;
        return;
    }
    gl::drawIndexedTriangles(ctx.gpu.vertexArray(), count, mesh.first_index + (lod ? mesh.index_count : 0),
                             mesh.base_vertex);
    ctx.stats.draw_calls += 1;
    ctx.stats.triangles += count / 3;
}

void drawObject(const DrawContext& ctx, const gl::Program& program, const View& view, int object_index) {
    const Object& object = ctx.scene.objects.at(static_cast<std::size_t>(object_index));
    for (const MeshPart& part : object.parts) drawMesh(ctx, program, view, object, part);
}

SurfaceDrawer::SurfaceDrawer(const DrawContext& ctx, SurfaceKind kind, std::function<void(const gl::Program&)> prepare)
    : ctx_(ctx), kind_(kind), prepare_(std::move(prepare)) {}

void SurfaceDrawer::drawObject(const View& view, int object_index, bool per_part_culling, PartFilter parts) {
    const Object& object = ctx_.scene.objects.at(static_cast<std::size_t>(object_index));
    in_use_ = nullptr;  // the pass's uniforms may have changed since the last object
    for (std::size_t p = 0; p < object.parts.size(); ++p) {
        const bool blended = drawnBlended(object, object.parts[p]);
        if ((parts == PartFilter::Opaque && blended) || (parts == PartFilter::Blended && !blended)) continue;
        drawPart(view, object_index, static_cast<int>(p), per_part_culling);
    }
}

void SurfaceDrawer::drawPart(const View& view, int object_index, int part_index, bool per_part_culling) {
    const Object& object = ctx_.scene.objects.at(static_cast<std::size_t>(object_index));
    const MeshPart& part = object.parts.at(static_cast<std::size_t>(part_index));
    const EnvironmentSource& env = ctx_.environments.at(static_cast<std::size_t>(object_index));
    const GpuMesh& mesh = ctx_.gpu.mesh(part.mesh);
    unsigned features = surfaceFeatures(part.material, env, mesh.vertex_colors);
    if (ctx_.output == Output::DisplayedImage) features |= surface_feature::kDisplayOut;
    if (mesh.index_count / 3 <= kFlatMaterialMaxTriangles) features |= surface_feature::kFlatMaterial;
    const gl::Program& program = ctx_.programs.surface(kind_, features, view.clipPlaneCount());
    if (&program != in_use_) {
        program.use();
        if (prepare_) prepare_(program);
        in_use_ = &program;
    }
    const bool other_program = &program != set_on_;
    set_on_ = &program;
    if (other_program || !(env == environment_)) {
        bindEnvironment(ctx_, program, env);
        environment_ = env;
    }
    const bool back_faces_culled = per_part_culling && !drawsBackFaces(object, part);
    if (per_part_culling) gl::setBackFaceCulling(back_faces_culled);
    if (other_program || !(part.material == material_) || object.normal_offset != normal_offset_) {
        setMaterial(ctx_, program, object, part.material);
        material_ = part.material;
        normal_offset_ = object.normal_offset;
    }
    // A layered draw reaches six faces through `view`'s eye: their frusta differ, the eye not.
    const ClusterCulling culling{.frustum = ctx_.options.cull && kind_ != SurfaceKind::Layered,
                                 .back_faces = ctx_.options.cull && back_faces_culled};
    drawMesh(ctx_, program, view, object, part, culling);
}

std::vector<BlendedPart> sortedBlendedParts(const DrawContext& ctx, const View& view, const std::vector<bool>& skip) {
    std::vector<BlendedPart> out;
    const glm::vec3 eye = view.eye;
    for (std::size_t i = 0; i < ctx.scene.objects.size(); ++i) {
        const Object& object = ctx.scene.objects[i];
        if (skip[i]) continue;
        for (std::size_t p = 0; p < object.parts.size(); ++p) {
            const MeshPart& part = object.parts[p];
            if (!drawnBlended(object, part)) continue;
            const Aabb& bounds = ctx.scene.meshes.at(static_cast<std::size_t>(part.mesh)).bounds;
            // Sorted where they are drawn: in the mirror world (R · world), seen from the real
            // eye, so that a reflection's order reverses as the mirror reverses depth.
            const glm::vec3 centre =
                glm::vec3(view.reflection * object.modelMatrix() * part.local * glm::vec4((bounds.min + bounds.max) * 0.5f, 1.0f));
            out.push_back({static_cast<int>(i), static_cast<int>(p), glm::distance(centre, eye)});
        }
    }
    // Farthest first; ties keep the scene's order (stable).
    std::stable_sort(out.begin(), out.end(), [](const BlendedPart& a, const BlendedPart& b) { return a.distance > b.distance; });
    return out;
}

void SurfaceDrawer::drawBlended(const View& view, const std::vector<BlendedPart>& parts) {
    for (const BlendedPart& b : parts) {
        in_use_ = nullptr;  // each part's object has its own environment
        drawPart(view, b.object, b.part, /*per_part_culling=*/true);
    }
}

gl::ScissorState scissorFor(const View& view, const RenderOptions& options) {
    // Without the stencil the reflection is not confined at all: the textbook's artifact.
    if (!options.scissor || !options.stencil || view.level == 0) return {};
    return {true, view.scissor.x0, view.scissor.y0, view.scissor.width(), view.scissor.height()};
}

}  // namespace speculum
