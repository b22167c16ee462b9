// Shadow maps: the casters' math, and the pass that draws and binds them.
#include "render/shadow_maps.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/state.hpp"
#include "math/projection.hpp"
#include "render/draw_context.hpp"
#include "shaders/common.glsl"

namespace speculum {

namespace {

std::vector<glm::vec3> corners(const Aabb& box) {
    std::vector<glm::vec3> out;
    for (int c = 0; c < 8; ++c) out.push_back(box.corner(c));
    return out;
}

// An up vector not parallel to `forward`.
glm::vec3 upFor(glm::vec3 forward) {
    return std::abs(forward.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// Normal offset in texels of the map: enough, with the slope-scaled bias, that a plane lit at
// grazing angles stays clear of its own depth (the acne test in tests/render/shadow_test.cpp).
constexpr float kNormalOffsetTexels = 1.5f;
// glPolygonOffset for the casters: two depth slopes and one depth step.
constexpr gl::DepthBias kCasterBias{2.0f, 1.0f};

// Whether a part's shadow is cut by its alpha: MASK parts where they are not drawn (glTF 2.0
// §3.9.4), and BLEND parts as if masked at ½ (a shadow map holds no partial cover; three.js and
// Godot cast blended surfaces' shadows by an alpha test too). A mirror's surface is opaque.
bool alphaTested(const Object& object, const MeshPart& part) {
    return part.material.alpha_mode != AlphaMode::Opaque && !object.mirror;
}

// The cutoff an alpha-tested caster is drawn with: BLEND parts are masked at ½.
float casterAlphaCutoff(const Material& m) { return m.alpha_mode == AlphaMode::Blend ? 0.5f : m.alpha_cutoff; }

// The alpha-tested caster's material: mesh.frag's alpha and the base colour texture's lookup.
void setAlphaTest(const DrawContext& ctx, const gl::Program& program, const Material& m) {
    program.set("u_alpha", m.alpha);
    program.set("u_alpha_cutoff", casterAlphaCutoff(m));
    program.set("u_has_base_color_texture", m.base_color_texture >= 0 ? 1 : 0);
    program.set("u_base_color_uv_transform", m.base_color_uv.matrix());
    program.set("u_base_color_uv_set", m.base_color_uv.tex_coord);
    gl::bindTextureUnit(gpu::kBaseColorUnit, m.base_color_texture >= 0 ? ctx.gpu.texture(m.base_color_texture) : 0);
}

}  // namespace

Aabb shadowBounds(const Scene& scene) {
    Aabb world;
    for (const Object& object : scene.objects) {
        const Aabb local = scene.objectBounds(object);
        if (local.empty()) continue;
        const glm::mat4 m = object.modelMatrix();
        for (glm::vec3 p : corners(local)) world.extend(glm::vec3(m * glm::vec4(p, 1.0f)));
    }
    return world;
}

std::optional<ShadowCaster> shadowCaster(const Light& light, const Aabb& bounds, int size) {
    if (bounds.empty()) return std::nullopt;
    const std::vector<glm::vec3> box = corners(bounds);
    ShadowCaster caster;
    if (light.type == LightType::Directional) {
        // An orthographic box around `bounds` as the light sees it (view space looks down −z).
        const glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
        const glm::vec3 d = glm::normalize(light.direction);
        const glm::mat4 view = glm::lookAt(centre - d, centre, upFor(d));
        Aabb seen;
        for (glm::vec3 p : box) seen.extend(glm::vec3(view * glm::vec4(p, 1.0f)));
        const float margin = 1e-3f * glm::length(seen.max - seen.min) + 1e-4f;
        const glm::mat4 projection = glm::ortho(seen.min.x - margin, seen.max.x + margin, seen.min.y - margin,
                                                seen.max.y + margin, -seen.max.z - margin, -seen.min.z + margin);
        caster.views.push_back(squareView(view, projection, centre - d, size));
        caster.shadow_from_world = projection * view;
        const float extent = std::max(seen.max.x - seen.min.x, seen.max.y - seen.min.y) + 2.0f * margin;
        caster.normal_offset = kNormalOffsetTexels * extent / float(size);
        caster.near = -seen.max.z - margin;
        caster.far = -seen.min.z + margin;
        return caster;
    }

    // Positional lights reach as far as the box's farthest corner (or their range).
    float farthest = 0.0f;
    for (glm::vec3 p : box) farthest = std::max(farthest, glm::length(p - light.position));
    if (light.range > 0.0f) farthest = std::min(farthest, light.range);
    if (farthest <= 0.0f) return std::nullopt;
    caster.far = farthest * 1.01f;
    caster.near = std::max(caster.far * 1e-3f, 1e-3f);
    caster.perspective = true;
    if (light.type == LightType::Spot && light.outer_cone_deg <= kWidestSpotMapDeg) {
        const glm::vec3 d = glm::normalize(light.direction);
        const float fov = 2.0f * glm::radians(light.outer_cone_deg) + glm::radians(2.0f);  // a margin for PCF
        const glm::mat4 view = glm::lookAt(light.position, light.position + d, upFor(d));
        const glm::mat4 projection = glm::perspective(fov, 1.0f, caster.near, caster.far);
        caster.views.push_back(squareView(view, projection, light.position, size));
        caster.shadow_from_world = projection * view;
        caster.normal_offset = kNormalOffsetTexels * 2.0f * std::tan(0.5f * fov) / float(size);
        return caster;
    }
    caster.cube = true;
    const int face_size = std::max(size / 2, 1);
    for (int face = 0; face < 6; ++face)
        caster.views.push_back(cubeFaceView(light.position, face, face_size, caster.near, caster.far));
    caster.normal_offset = kNormalOffsetTexels * 2.0f / float(face_size);  // 90°: 2 tan 45° per texel row
    return caster;
}

ShadowInputs shadowInputs(const Scene& scene, const std::vector<std::pair<int, ShadowCaster>>& casters,
                          std::uint64_t mesh_generation) {
    ShadowInputs in;
    in.add(static_cast<std::uint32_t>(mesh_generation));
    in.add(static_cast<std::uint32_t>(mesh_generation >> 32));
    in.add(static_cast<int>(casters.size()));
    for (const auto& [light, caster] : casters) {
        in.add(light);
        in.add(caster.cube ? 1 : 0);
        in.add(static_cast<int>(caster.views.size()));
        for (const View& view : caster.views) {
            in.add(view.width);
            in.add(view.height);
            in.add(view.view);
            in.add(view.projection);
            in.add(view.reflection);
            in.add(static_cast<int>(view.cull_planes.size()));
            for (glm::vec4 plane : view.cull_planes) in.add(plane);
        }
    }
    if (casters.empty()) return in;  // nothing drawn
    in.add(static_cast<int>(scene.objects.size()));
    for (const Object& object : scene.objects) {
        const Aabb bounds = scene.objectBounds(object);
        in.add(object.modelMatrix());
        in.add(bounds.min);
        in.add(bounds.max);
        in.add(static_cast<int>(object.parts.size()));
        for (const MeshPart& part : object.parts) {
            const Material& m = part.material;
            in.add(part.mesh);
            in.add(part.local);
            const bool tested = alphaTested(object, part);
            in.add(m.unlit ? 1 : 0);
            in.add(tested ? 1 : 0);
            in.add(m.uv_scale);
            if (!tested) continue;
            in.add(m.alpha);
            in.add(casterAlphaCutoff(m));
            in.add(m.base_color_texture);
            in.add(m.base_color_uv.matrix());
            in.add(m.base_color_uv.tex_coord);
        }
    }
    return in;
}

void ShadowMaps::ensure(int size, int layers, int cubes) {
    if (layers > layers_ || size != size_) {
        drawn_.reset();  // new maps hold nothing yet
        maps_ = gl::Texture(GL_TEXTURE_2D_ARRAY);
        maps_.storageLayers(1, GL_DEPTH_COMPONENT32F, size, size, std::max(layers, 1));
        maps_.setFilter(GL_LINEAR, GL_LINEAR);  // bilinear comparisons: hardware PCF
        maps_.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        maps_.setDepthCompare();
        layers_ = std::max(layers, 1);
    }
    if (cubes > cubes_count_ || size != size_) {
        drawn_.reset();
        cubes_ = gl::Texture(GL_TEXTURE_CUBE_MAP_ARRAY);
        const int face = std::max(size / 2, 1);
        cubes_.storageLayers(1, GL_DEPTH_COMPONENT32F, face, face, 6 * std::max(cubes, 1));
        cubes_.setFilter(GL_LINEAR, GL_LINEAR);
        cubes_.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        cubes_.setDepthCompare();
        cubes_count_ = std::max(cubes, 1);
    }
    size_ = size;
    if (!framebuffer_) {
        framebuffer_ = gl::Framebuffer::create();
        framebuffer_.setNoColorBuffers();
    }
    if (!block_) {
        block_ = gl::Buffer::create();
        block_.allocateDynamic(sizeof(gpu::ShadowBlock));
    }
}

bool ShadowMaps::render(const DrawContext& ctx) {
    const Scene& scene = ctx.scene;
    gpu::ShadowBlock block{};
    for (glm::vec4& m : block.shadow_map) m = glm::vec4(-1.0f, 0.0f, 0.0f, 0.0f);

    std::vector<std::pair<int, ShadowCaster>> casters;  // light index, caster
    if (ctx.options.shadows) {
        const Aabb bounds = shadowBounds(scene);
        const int count = std::min<int>(static_cast<int>(scene.lights.size()), gpu::kMaxLights);
        for (int i = 0; i < count; ++i) {
            const Light& light = scene.lights[static_cast<std::size_t>(i)];
            if (!light.cast_shadows) continue;
            if (std::optional<ShadowCaster> c = shadowCaster(light, bounds, ctx.options.shadow_map_size))
                casters.emplace_back(i, std::move(*c));
        }
    }
    int layers = 0, cubes = 0;
    for (const auto& [light, caster] : casters) (caster.cube ? cubes : layers) += 1;
    ensure(ctx.options.shadow_map_size, layers, cubes);
    ShadowInputs inputs = shadowInputs(scene, casters, ctx.gpu.generation());
    const bool draw = drawn_ != inputs;
    // Until every draw is done the maps hold neither list: a draw that throws leaves them
    // part drawn.
    if (draw) drawn_.reset();

    // Opaque casters draw depth alone; the alpha-tested program is fetched (and compiled) only
    // for a scene with MASK or BLEND parts.
    const gl::Program& opaque = ctx.programs.get(ProgramId::DepthOnly);
    bool texture_bound = false;
    int next_layer = 0, next_cube = 0;
    for (const auto& [light, caster] : casters) {
        const int index = caster.cube ? next_cube++ : next_layer++;
        for (std::size_t face = 0; draw && face < caster.views.size(); ++face) {
            const View& view = caster.views[face];
            if (caster.cube)
                framebuffer_.attach(GL_DEPTH_ATTACHMENT, cubes_, 0, 6 * index + static_cast<int>(face));
            else
                framebuffer_.attach(GL_DEPTH_ATTACHMENT, maps_, 0, index);
            const gl::TargetState target{framebuffer_.id(), view.width, view.height};
            gl::clearDepth(target);
            gl::apply(gl::presets::shadowCaster(target, kCasterBias));
            ctx.uniforms.bind(view, scene, ctx.options);
            opaque.use();
            const gl::Program* current = &opaque;
            for (const Object& object : scene.objects) {
                const glm::mat4 model = object.modelMatrix();
                if (!boxMayBeVisible(scene.objectBounds(object), model, view.cull_planes.data(),
                                     static_cast<int>(view.cull_planes.size())))
                    continue;
                for (const MeshPart& part : object.parts) {
                    if (part.material.unlit) continue;  // markers and light sources cast no shadow
                    const bool tested = alphaTested(object, part);
                    const gl::Program& program = tested ? ctx.programs.get(ProgramId::DepthAlphaTest) : opaque;
                    if (&program != current) {
                        program.use();
                        current = &program;
                    }
                    if (tested) {
                        setAlphaTest(ctx, program, part.material);
                        texture_bound = true;
                    }
                    drawMesh(ctx, program, view, object, part);  // both faces: the winding does not matter
                }
            }
        }
        const float first = static_cast<float>(index);
        block.shadow_map[light] = glm::vec4(first, caster.cube ? 1.0f : 0.0f, caster.normal_offset,
                                            caster.perspective ? 1.0f : 0.0f);
        block.shadow_from_world[light] = caster.shadow_from_world;
        block.shadow_light[light] = glm::vec4(scene.lights[static_cast<std::size_t>(light)].position, 1.0f);
        block.shadow_depth_range[light] = glm::vec4(caster.near, caster.far, 0.0f, 0.0f);
    }

    drawn_ = std::move(inputs);
    // The casters' base colour texture unbound, as the shadow units below are where unused.
    if (texture_bound) gl::bindTextureUnit(gpu::kBaseColorUnit, 0);
    block_.write(0, sizeof block, &block);
    block_.bindUniformRange(gpu::kShadowBlockBinding, 0, sizeof block);
    // Unbound when unused: a software rasteriser sets up every bound sampler on every draw.
    gl::bindTextureUnit(gpu::kShadowUnit, layers > 0 ? maps_.id() : 0);
    gl::bindTextureUnit(gpu::kShadowCubeUnit, cubes > 0 ? cubes_.id() : 0);
    return !casters.empty();
}

}  // namespace speculum
