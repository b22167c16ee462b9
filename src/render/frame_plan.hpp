// The frame as data: which views a frame draws, in which order, into which target, decided
// before any GL call (niagara's flat frame script; Filament's frame graph declares the same
// before it executes). Pure math over the scene, so it is unit-tested without pixels: how many
// levels two facing mirrors give, which mirrors are culled, what a probe face leaves out.
#pragma once

#include <vector>

#include "render/view.hpp"
#include "speculum/options.hpp"
#include "speculum/scene.hpp"

namespace speculum {

enum class NodeKind {
    Camera,         // the camera's own view, into the image
    StencilMirror,  // a view reflected through a planar mirror, inside its stencil level
    ProbeFace,      // one cube face of a probe, seen from the probe's centre (six-pass capture)
};

// Where a root node's pixels go.
struct PlanTarget {
    enum class Kind { Image, ProbeFace } kind = Kind::Image;
    int probe_object = -1;  // ProbeFace: the object whose probe it is
    int face = -1;          // ProbeFace: +X, −X, +Y, −Y, +Z, −Z
};

struct PlanNode {
    NodeKind kind = NodeKind::Camera;
    View view;               // what this node draws (view.level is its stencil level)
    int mirror = -1;         // StencilMirror: the mirror object it looks through
    ScreenRect rect;         // StencilMirror: the mirror's screen rectangle in the parent's view
    int parent = -1;         // StencilMirror: the node that sees the mirror; -1 for roots
    std::vector<int> children;  // the reflections this node's view shows, in object order
    PlanTarget target;       // the root's target, inherited by every node below it
};

// One step of the executor's flat loop.
struct PlanStep {
    enum class Op {
        BeginTarget,    // node: a root; bind its target and clear it
        MarkMirror,     // node: a reflection; stencil mark and depth reset of its mirror, in the parent's view
        DrawView,       // node: its scene pass, then its sky
        MirrorSurface,  // node: a reflection; its mirror's surface over it, in the parent's view
    } op;
    int node;
};

struct FramePlan {
    std::vector<PlanNode> nodes;  // roots and their reflections, depth first (a node before its children)
    std::vector<PlanStep> steps;  // draw order: deepest reflection first, each view after its mirrors

    // The reflections of the plan (StencilMirror nodes): FrameStats::mirrors_drawn.
    int reflectionCount() const;
    // Passes the steps run: three per reflection (mark, reset, surface), one per view.
    int passCount() const;
    // The mirrors among `node`'s objects whose surface their own pass draws (the scene pass
    // skips them), indexed by object.
    std::vector<bool> mirrorsDrawnBy(int node, std::size_t object_count) const;
};

// Adds `root` (a Camera or ProbeFace view into `target`) and every reflection it shows: each
// mirror not culled, on screen inside the parent's scissor and facing the eye, recursively to
// options.max_depth. Without the stencil a reflection covers its whole parent view.
void planView(FramePlan& plan, const Scene& scene, const RenderOptions& options, NodeKind kind, const View& root,
              PlanTarget target);

// The camera's view at width × height and its reflections.
FramePlan planCamera(const Scene& scene, int width, int height);

// The faces (bit i: face i) of the probe on `probe_object`, each from the object's centre and
// without the object itself, and their reflections.
FramePlan planProbeFaces(const Scene& scene, int probe_object, unsigned faces);

// The object's triangles in world space (a mirror's bounds on screen).
std::vector<glm::vec3> worldTriangles(const Scene& scene, const Object& object);

}  // namespace speculum
