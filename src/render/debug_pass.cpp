// Debug overlays over the main view.
#include "render/debug_pass.hpp"

#include <array>

#include "gl/state.hpp"
#include "render/display.hpp"

namespace speculum {

glm::vec3 stencilLevelColor(int level) {
    static constexpr std::array<glm::vec3, 8> kColors{{
        {0.1f, 0.9f, 0.1f},  // 1 green
        {0.1f, 0.4f, 1.0f},  // 2 blue
        {1.0f, 0.9f, 0.1f},  // 3 yellow
        {1.0f, 0.2f, 0.9f},  // 4 magenta
        {0.1f, 0.9f, 0.9f},  // 5 cyan
        {1.0f, 0.5f, 0.1f},  // 6 orange
        {0.6f, 0.3f, 1.0f},  // 7 violet
        {1.0f, 1.0f, 1.0f},  // 8 white
    }};
    const int i = ((level - 1) % 8 + 8) % 8;
    return kColors[static_cast<std::size_t>(i)];
}

void runStencilLevelsPass(const DrawContext& ctx, int max_level) {
    const gl::Program& program = ctx.programs.get(ProgramId::DebugColor);
    program.use();
    program.set("u_weight", kDebugOverlayWeight);
    for (int level = 1; level <= max_level; ++level) {
        gl::apply(gl::presets::overlayAtLevel(ctx.target, level));
        program.set("u_color", fromDisplay(stencilLevelColor(level)));  // radiance, like the image
        gl::drawFullscreenTriangle(ctx.empty_vertex_array);
        ctx.stats.draw_calls += 1;
    }
    ctx.stats.passes += 1;
}

void ReflectedFrustaPass::run(const DrawContext& ctx, const View& camera, const std::vector<View>& reflected) {
    struct LineVertex {
        glm::vec3 position;
        glm::vec3 color;
    };
    std::vector<LineVertex> lines;
    for (const View& v : reflected) {
        // Clip space of the reflected view (without an oblique near plane) narrowed to its
        // mirror's rectangle, taken back to the world: the corners of what the mirror shows.
        const glm::mat4 to_world = glm::inverse(subRectProjection(v.scissor, v.width, v.height) *
                                                v.camera_projection * v.view * v.reflection);
        glm::vec3 near_corner[4], far_corner[4];
        const glm::vec2 ndc[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        // As far as three times the distance from the virtual eye to the near corners' centre
        // through the mirror: the far plane itself is usually far outside the scene.
        for (int i = 0; i < 4; ++i) {
            glm::vec4 n = to_world * glm::vec4(ndc[i], -1.0f, 1.0f);
            glm::vec4 f = to_world * glm::vec4(ndc[i], 1.0f, 1.0f);
            near_corner[i] = glm::vec3(n) / n.w;
            far_corner[i] = glm::vec3(f) / f.w;
        }
        const float reach = 3.0f * glm::distance(v.virtual_eye, glm::vec3(ctx.scene.camera.target));
        for (glm::vec3& f : far_corner) {
            const glm::vec3 d = f - v.virtual_eye;
            if (glm::length(d) > reach) f = v.virtual_eye + d * (reach / glm::length(d));
        }
        const glm::vec3 color = fromDisplay(stencilLevelColor(v.level));
        auto line = [&](glm::vec3 a, glm::vec3 b) {
            lines.push_back({a, color});
            lines.push_back({b, color});
        };
        for (int i = 0; i < 4; ++i) {
            line(near_corner[i], near_corner[(i + 1) % 4]);
            line(far_corner[i], far_corner[(i + 1) % 4]);
            line(near_corner[i], far_corner[i]);
        }
    }
    if (lines.empty()) return;
    if (!vertex_array_) {
        vertex_array_ = gl::VertexArray::create();
        vertex_array_.floatAttribute(0, 3, 0);
        vertex_array_.floatAttribute(1, 3, sizeof(glm::vec3));
    }
    // A new buffer each frame: the previous frame's may still be read.
    vertices_ = gl::Buffer::create();
    vertices_.storage(lines.size() * sizeof(LineVertex), lines.data());
    vertex_array_.vertexBuffer(vertices_, sizeof(LineVertex));

    gl::apply(gl::presets::lines(ctx.target));
    ctx.uniforms.bind(camera, ctx.scene, ctx.options);
    ctx.programs.get(ProgramId::DebugLines).use();
    gl::drawLines(vertex_array_, static_cast<GLsizei>(lines.size()));
    ctx.stats.draw_calls += 1;
    ctx.stats.passes += 1;
}

}  // namespace speculum
