// The frame plan without pixels: which reflections a frame draws, at which levels, in which
// order, and what a probe face leaves out. Scenes are parsed from JSON (no GL).
#include "render/frame_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "speculum/scene_loader.hpp"

namespace speculum {
namespace {

// Two mirrors 4 apart facing each other along x; the camera between them looks at the left
// one, the right one behind it: the camera sees left, left's image sees right, and so on.
Scene facingMirrors(int max_depth, const std::string& extra_objects = "") {
    const std::string text = R"({
      "camera": {"position": [0.5, 1, 0], "target": [-2, 1, 0], "fov_y": 60},
      "objects": [
        {"name": "left", "shape": "quad", "size": [8, 3], "transform": {"translate": [-2, 1, 0], "rotate": [0, 90, 0]},
         "mirror": {}},
        {"name": "right", "shape": "quad", "size": [8, 3], "transform": {"translate": [2, 1, 0], "rotate": [0, -90, 0]},
         "mirror": {}})" + extra_objects + R"(
      ],
      "render": {"max_depth": )" + std::to_string(max_depth) + "}}";
    return parseScene(text, "facing.json", ".");
}

int countKind(const FramePlan& plan, NodeKind kind) {
    int n = 0;
    for (const PlanNode& node : plan.nodes) n += node.kind == kind;
    return n;
}

// Index of the first step with `op` on `node`, or -1.
int stepOf(const FramePlan& plan, PlanStep::Op op, int node) {
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
        if (plan.steps[i].op == op && plan.steps[i].node == node) return static_cast<int>(i);
    return -1;
}

TEST(FramePlan, FacingMirrorsGiveExactlyMaxDepthLevels) {
    for (int depth = 0; depth <= 6; ++depth) {
        const Scene scene = facingMirrors(depth);
        const FramePlan plan = planCamera(scene, 320, 180);
        ASSERT_EQ(plan.nodes.front().kind, NodeKind::Camera);
        EXPECT_EQ(countKind(plan, NodeKind::StencilMirror), depth) << "max_depth " << depth;
        // One chain: level k is seen through level k − 1, the mirrors alternating left, right, ...
        for (std::size_t i = 1; i < plan.nodes.size(); ++i) {
            const PlanNode& node = plan.nodes[i];
            EXPECT_EQ(node.view.level, static_cast<int>(i));
            EXPECT_EQ(node.parent, static_cast<int>(i) - 1);
            EXPECT_EQ(node.mirror, (i % 2 == 1) ? 0 : 1) << "level " << i;
            EXPECT_EQ(node.view.hidden_object, node.mirror);
        }
        EXPECT_EQ(plan.reflectionCount(), depth);
        // Nothing stands behind either mirror: each reflection's mark and surface, no depth
        // reset (depthResetRect), and each view's scene pass.
        EXPECT_EQ(plan.passCount(scene), 2 * depth + depth + 1);
    }
}

TEST(FramePlan, StepsDrawEachViewsObjectsThenItsMirrorsThenItsSky) {
    const FramePlan plan = planCamera(facingMirrors(3), 320, 180);
    ASSERT_EQ(viewOrder(facingMirrors(3).render, NodeKind::Camera), ViewOrder::ObjectsBeforeMirrors);
    ASSERT_EQ(plan.nodes.size(), 4u);
    EXPECT_EQ(plan.steps.front().op, PlanStep::Op::BeginTarget);
    EXPECT_EQ(plan.steps.front().node, 0);
    // View 0, mark 1, view 1, mark 2, view 2, mark 3, view 3, finish 3, surface 3, finish 2,
    // surface 2, finish 1, surface 1, finish 0.
    for (int node = 1; node <= 3; ++node) {
        const int parent_view = stepOf(plan, PlanStep::Op::DrawView, node - 1);
        const int mark = stepOf(plan, PlanStep::Op::MarkMirror, node);
        const int view = stepOf(plan, PlanStep::Op::DrawView, node);
        const int finish = stepOf(plan, PlanStep::Op::FinishView, node);
        const int surface = stepOf(plan, PlanStep::Op::MirrorSurface, node);
        const int parent_finish = stepOf(plan, PlanStep::Op::FinishView, node - 1);
        ASSERT_GE(mark, 0);
        EXPECT_LT(parent_view, mark);  // the mirror is marked only where the parent's objects leave it visible
        EXPECT_LT(mark, view);
        EXPECT_LT(view, finish);
        EXPECT_LT(finish, surface);
        EXPECT_LT(surface, parent_finish);  // the parent's sky only where its mirrors left the far plane
    }
    EXPECT_EQ(plan.steps.back().op, PlanStep::Op::FinishView);
    EXPECT_EQ(plan.steps.back().node, 0);
    // The camera's scene pass skips the left mirror (its surface pass drew it), not the right.
    const std::vector<bool> drawn = plan.mirrorsDrawnBy(0, 2);
    EXPECT_TRUE(drawn[0]);
    EXPECT_FALSE(drawn[1]);
}

TEST(FramePlan, WithoutTheStencilOrWithSsrEachViewIsDrawnAfterItsMirrors) {
    Scene no_stencil = facingMirrors(3);
    no_stencil.render.stencil = false;
    Scene ssr = facingMirrors(3);
    ssr.render.ssr = true;
    for (const Scene* scene : {&no_stencil, &ssr}) {
        EXPECT_EQ(viewOrder(scene->render, NodeKind::Camera), ViewOrder::MirrorsBeforeObjects);
        const FramePlan plan = planCamera(*scene, 320, 180);
        ASSERT_EQ(plan.nodes.size(), 4u);
        // Mark 1, mark 2, mark 3, view 3, surface 3, view 2, surface 2, view 1, surface 1, view 0.
        for (int node = 1; node <= 3; ++node) {
            const int mark = stepOf(plan, PlanStep::Op::MarkMirror, node);
            const int view = stepOf(plan, PlanStep::Op::DrawView, node);
            const int finish = stepOf(plan, PlanStep::Op::FinishView, node);
            const int surface = stepOf(plan, PlanStep::Op::MirrorSurface, node);
            const int parent_view = stepOf(plan, PlanStep::Op::DrawView, node - 1);
            ASSERT_GE(mark, 0);
            EXPECT_LT(mark, view);
            EXPECT_EQ(finish, view + 1);
            EXPECT_LT(finish, surface);
            EXPECT_LT(surface, parent_view);  // the parent's objects cover its mirror where in front
            if (node < 3) EXPECT_LT(mark, stepOf(plan, PlanStep::Op::MarkMirror, node + 1));
        }
        EXPECT_EQ(plan.steps.back().op, PlanStep::Op::FinishView);
        EXPECT_EQ(plan.steps[plan.steps.size() - 2].op, PlanStep::Op::DrawView);
    }
    // Probe faces write no SSR inputs: their objects come first.
    EXPECT_EQ(viewOrder(no_stencil.render, NodeKind::ProbeFace), ViewOrder::MirrorsBeforeObjects);
    EXPECT_EQ(viewOrder(ssr.render, NodeKind::ProbeFace), ViewOrder::ObjectsBeforeMirrors);
    // SSR needs reflections to trace: without them the order is the usual one.
    ssr.render.reflections = false;
    EXPECT_EQ(viewOrder(ssr.render, NodeKind::Camera), ViewOrder::ObjectsBeforeMirrors);
}

// A floor mirror (y = 0, 10 × 10) seen from above, under a ball, with `extra` objects.
Scene ballOverFloorMirror(const std::string& extra = "", const std::string& render = "") {
    const std::string text = R"({
      "camera": {"position": [0, 3, 8], "target": [0, 0.5, 0], "fov_y": 45},
      "objects": [
        {"name": "floor", "shape": "quad", "size": [10, 10], "transform": {"rotate": [-90, 0, 0]}, "mirror": {}},
        {"name": "ball", "shape": "sphere", "radius": 0.5, "transform": {"translate": [0, 1, 0]}})" +
                             extra + R"(
      ],
      "render": {"max_depth": 1)" + render + "}}";
    return parseScene(text, "floor.json", ".");
}

// The reset's pixels, or an empty rectangle where the plan has no reset.
ScreenRect resetPixels(const Scene& scene) {
    const FramePlan plan = planCamera(scene, 320, 180);
    EXPECT_EQ(plan.reflectionCount(), 1);
    const PlanNode& node = plan.nodes.at(1);
    const int reset = stepOf(plan, PlanStep::Op::ResetMirrorDepth, 1);
    EXPECT_EQ(reset >= 0, !node.depth_reset_rect.empty());
    if (reset < 0) {
        EXPECT_EQ(plan.passCount(scene), 2 + 2);  // mark and surface; the two views
        return {};
    }
    EXPECT_EQ(reset, stepOf(plan, PlanStep::Op::MarkMirror, 1) + 1);  // between the mark and the reflection
    EXPECT_EQ(plan.passCount(scene), 3 + 2);
    EXPECT_EQ(node.depth_reset_rect.intersect(node.rect), node.depth_reset_rect) << "outside the mirror";
    return node.depth_reset_rect;
}

TEST(FramePlan, AMirrorsDepthIsResetOnlyWhereSomethingMayReachBehindIt) {
    const Scene ball = ballOverFloorMirror();
    const ScreenRect mirror = planCamera(ball, 320, 180).nodes.at(1).rect;
    // The ball is above the floor: inside the mark the depth is the far plane already.
    EXPECT_TRUE(resetPixels(ball).empty());
    // A post through the floor: its lower half, behind the mirror, was drawn where the mirror is
    // marked.
    const std::string through = R"(,
        {"name": "post", "shape": "box", "size": [0.4, 2, 0.4], "transform": {"translate": [2, 0, 0]}})";
    const Scene post = ballOverFloorMirror(through);
    const ScreenRect reset = resetPixels(post);
    ASSERT_FALSE(reset.empty());
    // Only its own pixels are reset: the window bounds of its box's corners, within the mirror's.
    const glm::mat4 to_clip = planCamera(post, 320, 180).nodes.front().view.worldToClip();
    glm::vec2 low(1e9f), high(-1e9f);
    for (float x : {1.8f, 2.2f})
        for (float y : {-1.0f, 1.0f})
            for (float z : {-0.2f, 0.2f}) {
                const glm::vec4 c = to_clip * glm::vec4(x, y, z, 1.0f);
                const glm::vec2 window = (glm::vec2(c) / c.w * 0.5f + 0.5f) * glm::vec2(320.0f, 180.0f);
                low = glm::min(low, window);
                high = glm::max(high, window);
            }
    const ScreenRect expected = ScreenRect{static_cast<int>(std::floor(low.x)), static_cast<int>(std::floor(low.y)),
                                           static_cast<int>(std::ceil(high.x)), static_cast<int>(std::ceil(high.y))}
                                    .intersect(mirror);
    EXPECT_EQ(reset, expected);
    EXPECT_LT(reset.width(), mirror.width() / 4);
    // Without the scissor the reset is whole (the switch measures what the scissor saves).
    Scene no_scissor = post;
    no_scissor.render.scissor = false;
    EXPECT_EQ(resetPixels(no_scissor), mirror);
    // The same post behind the camera (outside its frustum) draws nothing there.
    const std::string behind_camera = R"(,
        {"name": "post", "shape": "box", "size": [0.4, 2, 0.4], "transform": {"translate": [0, 0, 12]}})";
    EXPECT_TRUE(resetPixels(ballOverFloorMirror(behind_camera)).empty());
    // Resting on the floor: within the margin of the plane, where depth rounding could mark it.
    const std::string resting = R"(,
        {"name": "pebble", "shape": "sphere", "radius": 0.3, "transform": {"translate": [-2, 0.3, 0]}})";
    EXPECT_FALSE(resetPixels(ballOverFloorMirror(resting)).empty());
    // A second floor under the mirror, coplanar with it: the mirror is marked only where nearer.
    const std::string coplanar = R"(,
        {"name": "tiles", "shape": "quad", "size": [20, 20], "transform": {"rotate": [-90, 0, 0]}})";
    EXPECT_EQ(resetPixels(ballOverFloorMirror(coplanar)), mirror);
    // The stencil levels view keeps the whole reset (its siblings stay at L+1, which it covers).
    EXPECT_EQ(resetPixels(ballOverFloorMirror("", R"(, "debug_view": "stencil_levels")")), mirror);
    // Without the stencil there is no mark to reset.
    Scene no_stencil = post;
    no_stencil.render.stencil = false;
    EXPECT_TRUE(resetPixels(no_stencil).empty());
}

TEST(FramePlan, MirrorsOutOfViewOrSeenFromBehindGiveNoNode) {
    // The camera turned away from both mirrors, along the corridor: neither is in its frustum.
    Scene along = facingMirrors(4);
    along.camera.target = {0.5f, 1.0f, -5.0f};
    along.camera.fov_y_deg = 20.0f;
    EXPECT_EQ(planCamera(along, 320, 180).nodes.size(), 1u);
    along.render.cull = false;  // not culled, but off screen: still no reflection
    EXPECT_EQ(planCamera(along, 320, 180).nodes.size(), 1u);

    // Behind a one-sided mirror: the camera sees no reflection in it (it is drawn as its base
    // material). The right mirror's image sees the left one from the front, so level 2 does.
    Scene behind = facingMirrors(4);
    behind.camera.position = {-3.0f, 1.0f, 0.5f};
    behind.camera.target = {0.0f, 1.0f, 0.0f};
    const FramePlan plan = planCamera(behind, 320, 180);
    ASSERT_EQ(plan.nodes.front().children.size(), 1u);
    EXPECT_EQ(plan.nodes[static_cast<std::size_t>(plan.nodes.front().children[0])].mirror, 1);
    for (const PlanNode& node : plan.nodes)
        if (node.parent == 0) EXPECT_NE(node.mirror, 0) << "the left mirror seen from behind";

    Scene off = facingMirrors(4);
    off.render.reflections = false;
    EXPECT_EQ(planCamera(off, 320, 180).nodes.size(), 1u);
}

TEST(FramePlan, WithoutTheStencilAReflectionCoversItsWholeParentView) {
    Scene scene = facingMirrors(1);
    scene.render.stencil = false;
    const FramePlan plan = planCamera(scene, 320, 180);
    ASSERT_EQ(plan.nodes.size(), 2u);
    EXPECT_EQ(plan.nodes[1].rect.width(), 320);
    EXPECT_EQ(plan.nodes[1].rect.height(), 180);
}

TEST(FramePlan, AProbeFaceLeavesOutTheProbesObject) {
    // A mirror that is also a probe, between the facing mirrors.
    Scene scene = facingMirrors(2, R"(,
        {"name": "probe_mirror", "shape": "quad", "size": [1, 1], "transform": {"translate": [0, 1, 0], "rotate": [0, 90, 0]},
         "mirror": {"two_sided": true}, "probe": {"resolution": 16}})");
    const FramePlan plan = planProbeFaces(scene, 2, 0x3F);
    EXPECT_EQ(countKind(plan, NodeKind::ProbeFace), 6);
    int roots = 0;
    for (const PlanNode& node : plan.nodes) {
        // The faces never look through the probe's own object; reflections of the faces may
        // show it (a chrome ball sees itself in a wall mirror).
        if (node.parent >= 0 && plan.nodes[static_cast<std::size_t>(node.parent)].kind == NodeKind::ProbeFace)
            EXPECT_NE(node.mirror, 2) << "a probe face reflected through the probe's own object";
        if (node.kind != NodeKind::ProbeFace) continue;
        EXPECT_EQ(node.view.hidden_object, 2);
        EXPECT_EQ(node.target.kind, PlanTarget::Kind::ProbeFace);
        EXPECT_EQ(node.target.probe_object, 2);
        EXPECT_EQ(node.target.face, roots++);
    }
    // The ±X faces look at the facing mirrors and see reflections; the probe's own mirror none.
    EXPECT_GT(countKind(plan, NodeKind::StencilMirror), 0);
    // One face alone (round robin): one root.
    const FramePlan one = planProbeFaces(scene, 2, 1u << 3);
    EXPECT_EQ(countKind(one, NodeKind::ProbeFace), 1);
    EXPECT_EQ(one.nodes.front().target.face, 3);
}

// The facing mirrors with the left one drawn into a texture: `extra` goes into its mirror block.
Scene textureLeft(int max_depth, const std::string& extra = "") {
    const std::string text = R"({
      "camera": {"position": [0.5, 1, 0], "target": [-2, 1, 0], "fov_y": 60},
      "objects": [
        {"name": "left", "shape": "quad", "size": [8, 3], "transform": {"translate": [-2, 1, 0], "rotate": [0, 90, 0]},
         "mirror": {"method": "texture")" + extra + R"(}},
        {"name": "right", "shape": "quad", "size": [8, 3], "transform": {"translate": [2, 1, 0], "rotate": [0, -90, 0]},
         "mirror": {}}
      ],
      "render": {"max_depth": )" + std::to_string(max_depth) + "}}";
    return parseScene(text, "facing.json", ".");
}

TEST(FramePlan, ATextureMirrorDrawsItsReflectionIntoItsOwnTargetBeforeItsSurface) {
    const Scene scene = textureLeft(3);
    const FramePlan plan = planCamera(scene, 320, 180);
    ASSERT_EQ(plan.nodes.size(), 4u);
    const PlanNode& texture = plan.nodes[1];
    EXPECT_EQ(texture.kind, NodeKind::TextureMirror);
    EXPECT_EQ(texture.target.kind, PlanTarget::Kind::MirrorTexture);
    EXPECT_EQ(texture.target_node, 1);
    EXPECT_EQ(texture.stencil_level, 0) << "a fresh stencil in its own target";
    EXPECT_EQ(texture.view.level, 1);
    // The stencil mirror seen in it counts its levels from the texture's own 0, in its target.
    const PlanNode& inside = plan.nodes[2];
    EXPECT_EQ(inside.kind, NodeKind::StencilMirror);
    EXPECT_EQ(inside.parent, 1);
    EXPECT_EQ(inside.target_node, 1);
    EXPECT_EQ(inside.stencil_level, 1);
    EXPECT_EQ(inside.view.level, 2);
    // And the texture mirror seen in that one has a target of its own again.
    EXPECT_EQ(plan.nodes[3].kind, NodeKind::TextureMirror);
    EXPECT_EQ(plan.nodes[3].target.texture, 1);
    EXPECT_EQ(plan.textureCount(), 2);
    EXPECT_EQ(plan.reflectionCount(), 3);
    // Order: the camera's objects, the texture's target, its own view, everything inside it,
    // its sky, the resolve, then its surface in the camera's target, and the camera's sky last.
    const int camera = stepOf(plan, PlanStep::Op::DrawView, 0);
    const int begin = stepOf(plan, PlanStep::Op::BeginTarget, 1);
    const int view = stepOf(plan, PlanStep::Op::DrawView, 1);
    const int inner = stepOf(plan, PlanStep::Op::MarkMirror, 2);
    const int finish = stepOf(plan, PlanStep::Op::FinishView, 1);
    const int resolve = stepOf(plan, PlanStep::Op::ResolveReflection, 1);
    const int surface = stepOf(plan, PlanStep::Op::TextureSurface, 1);
    const int camera_finish = stepOf(plan, PlanStep::Op::FinishView, 0);
    EXPECT_TRUE(camera < begin && begin < view && view < inner && inner < finish && finish < resolve &&
                resolve < surface && surface < camera_finish)
        << camera << " " << begin << " " << view << " " << inner << " " << finish << " " << resolve << " "
        << surface << " " << camera_finish;
    EXPECT_EQ(stepOf(plan, PlanStep::Op::MarkMirror, 1), -1) << "no stencil mark for a texture mirror";
    // The camera's scene pass leaves the mirror to its surface pass.
    EXPECT_TRUE(plan.mirrorsDrawnBy(0, scene.objects.size())[0]);
}

TEST(FramePlan, ATextureCoversTheMirrorsRectangleAndItsGuardBandAtItsResolutionScale) {
    for (float scale : {1.0f, 0.5f, 0.25f}) {
        const Scene scene =
            textureLeft(1, R"(, "resolution_scale": )" + std::to_string(scale) + R"(, "guard_band": 0.1)");
        const FramePlan plan = planCamera(scene, 320, 180);
        ASSERT_EQ(plan.nodes.size(), 2u);
        const PlanNode& node = plan.nodes[1];
        const ScreenRect& r = node.rect;
        const ScreenRect& t = node.texture_rect;
        const int gx = int(std::ceil(0.1f * float(r.width()))), gy = int(std::ceil(0.1f * float(r.height())));
        EXPECT_EQ(t.x0, r.x0 - gx);
        EXPECT_EQ(t.x1, r.x1 + gx);
        EXPECT_EQ(t.y0, r.y0 - gy);
        EXPECT_EQ(t.y1, r.y1 + gy);
        EXPECT_EQ(node.view.width, int(std::ceil(float(t.width()) * scale))) << scale;
        EXPECT_EQ(node.view.height, int(std::ceil(float(t.height()) * scale))) << scale;
        EXPECT_EQ(node.view.scissor, (ScreenRect{0, 0, node.view.width, node.view.height}));
        // The texture's corners are the covered rectangle's: a world point on the mirror lands in
        // the texture where it lands in the camera's pixels.
        const glm::vec3 p{-2.0f, 1.2f, 0.7f};
        const glm::vec4 cam = plan.nodes[0].view.worldToClip() * glm::vec4(p, 1);
        const glm::vec4 tex = node.view.projection * node.view.view * glm::vec4(p, 1);  // on the plane R·p = p
        const glm::vec2 cam_px = (glm::vec2(cam) / cam.w * 0.5f + 0.5f) * glm::vec2(320, 180);
        const glm::vec2 tex_uv = glm::vec2(tex) / tex.w * 0.5f + 0.5f;
        const glm::vec2 expected = (cam_px - glm::vec2(t.x0, t.y0)) / glm::vec2(t.width(), t.height());
        EXPECT_NEAR(tex_uv.x, expected.x, 1e-4f) << scale;
        EXPECT_NEAR(tex_uv.y, expected.y, 1e-4f) << scale;
    }
}

}  // namespace
}  // namespace speculum
