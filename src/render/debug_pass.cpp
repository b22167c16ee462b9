// Debug overlays over the main view.
#include "render/debug_pass.hpp"

#include <array>

#include "gl/state.hpp"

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
    glBindVertexArray(ctx.empty_vertex_array);
    for (int level = 1; level <= max_level; ++level) {
        gl::PipelineState s;
        s.depth_test = false;
        s.depth_write = false;
        s.cull_back_faces = false;
        s.stencil = {true, GL_EQUAL, level, 0xFF, 0x00, GL_KEEP, GL_KEEP, GL_KEEP};
        s.blend = gl::BlendMode::DualSourceOver;
        gl::apply(s);
        program.set("u_color", stencilLevelColor(level));
        glDrawArrays(GL_TRIANGLES, 0, 3);
        ctx.stats.draw_calls += 1;
    }
    ctx.stats.passes += 1;
}

}  // namespace speculum
