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
    TextureMirror,  // a view reflected through a planar mirror into its own offscreen texture
    ProbeFace,      // one cube face of a probe, seen from the probe's centre (six-pass capture)
};

// Where a root node's pixels go.
struct PlanTarget {
    enum class Kind { Image, ProbeFace, MirrorTexture } kind = Kind::Image;
    int probe_object = -1;  // ProbeFace: the object whose probe it is
    int face = -1;          // ProbeFace: +X, −X, +Y, −Y, +Z, −Z
    int texture = -1;       // MirrorTexture: which of the frame's reflection textures (0, 1, ...)
};

struct PlanNode {
    NodeKind kind = NodeKind::Camera;
    View view;               // what this node draws (view.level: mirrors it is seen through)
    int mirror = -1;         // reflections: the mirror object it looks through
    ScreenRect rect;         // reflections: the mirror's screen rectangle in the parent's view
    int parent = -1;         // reflections: the node that sees the mirror; -1 for roots
    std::vector<int> children;  // the reflections this node's view shows, in object order
    PlanTarget target;       // where its pixels go: its own (roots, texture mirrors) or its parent's
    int target_node = -1;    // the node whose BeginTarget binds that target (itself, or an ancestor)
    int stencil_level = 0;   // its stencil value in that target: 0 for a target's own view
    // StencilMirror: the pixels of `rect` whose depth its reset returns to the far plane
    // (depthResetRect; empty: no reset).
    ScreenRect depth_reset_rect;
    // TextureMirror: the parent's pixels its texture covers (rect and guard band); the texture
    // holds them at the mirror's resolution scale, view.width × view.height pixels.
    ScreenRect texture_rect;
};

// One step of the executor's flat loop.
struct PlanStep {
    enum class Op {
        BeginTarget,    // node: a root or a texture mirror; bind its target and clear it
        MarkMirror,     // node: a reflection; stencil mark of its mirror, in the parent's view
        ResetMirrorDepth,  // node: a reflection; the far plane inside its mark, where it may hold nearer depth
        DrawView,       // node: its scene pass (opaque and alpha-tested parts)
        FinishView,     // node: its sky, then its blended parts, over its view and its mirrors
        MirrorSurface,  // node: a reflection; its mirror's surface over it, in the parent's view
        ResolveReflection,  // node: a texture mirror; its samples averaged, blurred by its roughness
        TextureSurface,     // node: a texture mirror; its mirror's surface sampling it, in the parent's view
    } op;
    int node;
};

struct FramePlan {
    std::vector<PlanNode> nodes;  // roots and their reflections, depth first (a node before its children)
    std::vector<PlanStep> steps;  // draw order: each view's objects, its mirrors (recursively), its sky (ViewOrder)

    // The reflections of the plan (stencil and texture mirror nodes): FrameStats::mirrors_drawn.
    int reflectionCount() const;
    // Passes the steps run: two or three per stencil reflection (mark, the reset where it has one,
    // surface), one per view,
    // and per texture reflection its surface and its resolve (one pass, or four with the blur).
    int passCount(const Scene& scene) const;
    // The frame's reflection textures (TextureMirror nodes).
    int textureCount() const;
    // The mirrors among `node`'s objects whose surface their own pass draws (the scene pass
    // skips them), indexed by object.
    std::vector<bool> mirrorsDrawnBy(int node, std::size_t object_count) const;
};

// Where a view's objects come among its mirrors' steps.
enum class ViewOrder {
    // The view's objects first: a mirror is then marked only where it is visible, and neither
    // its reflection nor its surface is shaded under what stands in front of it (the stencil
    // and depth tests reject those fragments before shading). OpenSceneGraph's osgreflect order.
    ObjectsBeforeMirrors,
    // The textbook's order, each view after its mirrors (deepest reflection first). Kept without
    // the stencil, whose artifact is the reflection over the whole view under the scene, and with
    // SSR in the camera's plan, whose inputs the camera's scene pass writes: a mirror drawn later
    // over an object would leave that object's inputs under the mirror.
    MirrorsBeforeObjects,
};

// Whether SSR runs over the camera's image: it traces reflections, so both switches count.
bool screenSpaceReflectionsOn(const RenderOptions& options);

// The order the renderer draws a plan rooted at a `root` view with `options` (see ViewOrder).
ViewOrder viewOrder(const RenderOptions& options, NodeKind root);

// Adds `root` (a Camera or ProbeFace view into `target`) and every reflection it shows: each
// mirror not culled, on screen inside the parent's scissor and facing the eye, recursively to
// options.max_depth. Without the stencil a stencil reflection covers its whole parent view.
void planView(FramePlan& plan, const Scene& scene, const RenderOptions& options, NodeKind kind, const View& root,
              PlanTarget target);

// The camera's view at width × height and its reflections.
FramePlan planCamera(const Scene& scene, int width, int height);

// The pixels of `rect` (the mirror's screen rectangle in `parent`) where the depth inside the
// mark of `mirror` (an object index) may be nearer than the far plane, so that its reflection
// needs the depth reset there first; empty where it needs none. The mark sets the stencil only
// where the mirror is nearer than the depth drawn there, and the view's region started at the
// far plane, so only an object drawn in `parent` that reaches behind the mirror's plane (as the
// parent's eye sees it) can have left depth there, inside its own screen bounds: the mirror's
// own surface is drawn later by its pass, the sky and blended parts after the reflection.
ScreenRect depthResetRect(const Scene& scene, const View& parent, int mirror, const ScreenRect& rect);

// The faces (bit i: face i) of the probe on `probe_object`, each from the object's centre and
// without the object itself, and their reflections.
FramePlan planProbeFaces(const Scene& scene, int probe_object, unsigned faces);

// The object's triangles in world space (a mirror's bounds on screen).
std::vector<glm::vec3> worldTriangles(const Scene& scene, const Object& object);

}  // namespace speculum
