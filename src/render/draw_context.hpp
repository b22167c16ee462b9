// What every pass of a frame reads: the scene, its GPU copy, the options, the programs, and the
// frame's counters. Passes take it by reference; none of them owns it.
#pragma once

#include <vector>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "render/gpu_scene.hpp"
#include "render/profiler.hpp"
#include "render/view.hpp"
#include "speculum/renderer.hpp"
#include "speculum/scene.hpp"

namespace speculum {

struct Programs {
    gl::Program surface;         // lit or unlit meshes
    gl::Program mirror_surface;  // a mirror over its reflection (dual-source blend)
    gl::Program depth_only;      // stencil marks
    gl::Program depth_far;       // depth reset to the far plane
};

// The per-view uniform block, one slot per view and frame so that no write waits for a draw.
class ViewUniforms {
public:
    void beginFrame();
    // Writes the block for `view` into a fresh slot and binds it.
    void bind(const View& view, const Scene& scene, const RenderOptions& options);

private:
    gl::Buffer buffer_;
    GLint alignment_ = 256;
    int capacity_ = 0;
    int next_ = 0;
};

struct DrawContext {
    const Scene& scene;
    const GpuScene& gpu;
    const RenderOptions& options;
    const Programs& programs;
    ViewUniforms& uniforms;
    Profiler& profiler;
    FrameStats& stats;
};

// Draws every part of an object with `program` (uniforms for the material set by the caller for
// each part through `set_material`), with the winding flipped where the transform mirrors.
void drawObject(const DrawContext& ctx, const gl::Program& program, const View& view, const Object& object,
                bool set_material);

// The scissor box of a reflected view: its mirror's screen rectangle (none for the camera).
gl::ScissorState scissorFor(const View& view, const RenderOptions& options);

// The object's triangles in world space (mirror bounds on screen).
std::vector<glm::vec3> worldTriangles(const Scene& scene, const Object& object);

}  // namespace speculum
