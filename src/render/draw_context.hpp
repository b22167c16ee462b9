// What every pass of a frame reads: the scene, its GPU copy, the options, the programs, and the
// frame's counters. Passes take it by reference; none of them owns it.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "render/gpu_scene.hpp"
#include "render/programs.hpp"
#include "render/profiler.hpp"
#include "render/view.hpp"
#include "speculum/renderer.hpp"
#include "speculum/scene.hpp"

namespace speculum {

// How an object reflects its surroundings this frame: its own probe's prefiltered cube map,
// the scene's environment cube map, or a uniform radiance.
struct EnvironmentSource {
    GLuint cube = 0;  // prefiltered radiance cube map; 0: `uniform_radiance`
    float max_lod = 0.0f;
    glm::vec3 uniform_radiance{0.0f};
    bool box_projection = false;
    Aabb box;
    glm::vec3 probe_position{0.0f};
    bool probe = false;  // the object's own probe (not the scene's environment)
    bool operator==(const EnvironmentSource&) const = default;
};

struct FramePlan;

// The per-view uniform block, one slot per view and frame so that no write waits for a draw.
class ViewUniforms {
public:
    void beginFrame();
    // Writes one block per node of `plan` in one upload; node i's block is slot first + i.
    int writePlan(const FramePlan& plan, const Scene& scene, const RenderOptions& options);
    void bindSlot(int slot) const;
    // Writes the block for a view outside any plan into a fresh slot and binds it.
    void bind(const View& view, const Scene& scene, const RenderOptions& options);

private:
    // `count` consecutive fresh slots; the first one's index.
    int reserve(int count);
    GLint stride() const;

    gl::Buffer buffer_;
    GLint alignment_ = 256;
    int capacity_ = 0;
    int next_ = 0;
};

struct DrawContext {
    const Scene& scene;
    const GpuScene& gpu;
    const RenderOptions& options;
    Programs& programs;
    ViewUniforms& uniforms;
    Profiler& profiler;
    FrameStats& stats;
    Output output;                                       // the image, or a probe's cube face
    const std::vector<EnvironmentSource>& environments;  // per object
    GLuint sky_cube = 0;                                 // the environment's radiance cube; 0: a colour
    GLuint empty_vertex_array = 0;                       // for full-screen triangles
    gl::TargetState target{};                            // where this view's passes draw
    // Output::DisplayedImage over reflections: the radiance the reflections were drawn in,
    // which the camera's mirror surfaces read at their own pixel (0: none).
    GLuint reflected_radiance = 0;
    // Radiance where a view sees no surface (its clear colour; a sky cube draws over it).
    glm::vec3 background{0.0f};
};

// Draws every part of an object with `program`, unshaded (depth and stencil passes: no material
// uniforms), with the winding flipped where the transform mirrors. Back faces are culled as the
// pass's state says.
void drawObject(const DrawContext& ctx, const gl::Program& program, const View& view, int object_index);
// Which of a mesh's clusters a draw leaves out before the GL sees them (render.cull). Either
// test only drops clusters whose triangles the GL would not draw anyway, so the image stays.
struct ClusterCulling {
    bool frustum = false;     // outside the view's cull planes (not for draws that reach other views)
    bool back_faces = false;  // facing away from the eye: only where the draw culls back faces
};

// One part with `program` in use: its model and normal matrices, uv scale and winding, the draw
// of its clusters that `culling` keeps, and its count in ctx.stats.
void drawMesh(const DrawContext& ctx, const gl::Program& program, const View& view, const Object& object,
              const MeshPart& part, ClusterCulling culling = {});

// The surface_feature bits (render/programs.hpp) a material needs under an environment, on a
// mesh with or without vertex colours.
unsigned surfaceFeatures(const Material& material, const EnvironmentSource& environment, bool vertex_colors);

// Meshes of at most this many triangles take their material flat (surface_feature::kFlatMaterial):
// quads, boxes, the sphere shape (2,208) and low-poly models, whose triangles are few and mostly
// cover many pixels each; dense meshes keep the uniforms. A property of the mesh, not of the
// view, so that a part never switches programs (compiling one mid-animation) as it moves.
// Measured flat against uniform at 1280x720: 64 spheres (4x MSAA) 0.95x the frame, the 50k knot 1.03x.
inline constexpr int kFlatMaterialMaxTriangles = 4096;

// Which of an object's parts a pass draws: a blended one (glTF BLEND) waits for the blend pass.
enum class PartFilter { All, Opaque, Blended };

// Whether a part is drawn blended, in the blend pass: a BLEND material's, except on a mirror,
// whose surface is drawn opaque (its stencil mark covers all of it).
inline bool drawnBlended(const Object& object, const MeshPart& part) {
    return part.material.alpha_mode == AlphaMode::Blend && !object.mirror;
}
inline bool hasBlendedParts(const Object& object) {
    return std::any_of(object.parts.begin(), object.parts.end(),
                       [&](const MeshPart& part) { return drawnBlended(object, part); });
}

// The blended parts (glTF BLEND) of the scene's visible objects, sorted back to front by the
// distance of each part's centre from the view's eye, in the view's mirror world; `skip(i)`
// leaves object i out.
struct BlendedPart {
    int object, part;
    float distance;
};
std::vector<BlendedPart> sortedBlendedParts(const DrawContext& ctx, const View& view, const std::vector<bool>& skip);

// Draws shaded parts for one pass: each part with the mesh.frag variant of `kind` that its
// material and its object's environment need, its material uniforms set per part, and the winding
// flipped where the transform mirrors. `prepare` sets the pass's own uniforms on each program
// it makes current (at every object's first part, and where a part needs another variant).
class SurfaceDrawer {
public:
    SurfaceDrawer(const DrawContext& ctx, SurfaceKind kind, std::function<void(const gl::Program&)> prepare = {});
    // With `per_part_culling`, back faces are culled part by part except for double-sided
    // materials and mirrors (seen from behind as their base material); otherwise the pass's
    // state decides.
    void drawObject(const View& view, int object_index, bool per_part_culling = false,
                    PartFilter parts = PartFilter::All);
    // Blended parts in the order given (sortedBlendedParts), the pass's state set by the caller.
    void drawBlended(const View& view, const std::vector<BlendedPart>& parts);

private:
    void drawPart(const View& view, int object_index, int part_index, bool per_part_culling);

    const DrawContext& ctx_;
    SurfaceKind kind_;
    std::function<void(const gl::Program&)> prepare_;
    const gl::Program* in_use_ = nullptr;  // the current program, for this object
    // What the last part set, so that a part like it sets nothing again (many objects share a
    // material's values, and each uniform and binding costs the driver per draw): the program
    // its material and environment went to, and their values. Texture units are the context's,
    // so a material is set again on any other program, whose units may have been rebound.
    const gl::Program* set_on_ = nullptr;
    Material material_;
    glm::vec2 normal_offset_{0.0f};
    EnvironmentSource environment_;
};

// The stencil-levels debug view keeps each mirror's level after its surface pass (final image
// only, not probe faces), so that the levels survive to the end of the frame for display.
inline bool keepsStencilLevels(const DrawContext& ctx) {
    return ctx.options.debug_view == DebugView::StencilLevels && ctx.output == Output::Image;
}

// The scissor box of a reflected view: its mirror's screen rectangle (none for the camera).
gl::ScissorState scissorFor(const View& view, const RenderOptions& options);

}  // namespace speculum
