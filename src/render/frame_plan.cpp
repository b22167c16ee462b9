// The frame plan: views and reflections decided once, before drawing (frame_plan.hpp).
#include "render/frame_plan.hpp"

#include <algorithm>
#include <cmath>

namespace speculum {

namespace {

// The parent's pixels a texture mirror's texture covers: its rectangle grown by the guard band
// on each side (beyond the screen if need be: bent and blurred lookups reach past the mirror).
ScreenRect guardedRect(const ScreenRect& rect, float guard_band) {
    const int gx = static_cast<int>(std::ceil(guard_band * static_cast<float>(rect.width())));
    const int gy = static_cast<int>(std::ceil(guard_band * static_cast<float>(rect.height())));
    return {rect.x0 - gx, rect.y0 - gy, rect.x1 + gx, rect.y1 + gy};
}

int textureNodes(const FramePlan& plan) {
    return static_cast<int>(std::count_if(plan.nodes.begin(), plan.nodes.end(),
                                          [](const PlanNode& n) { return n.kind == NodeKind::TextureMirror; }));
}

// Adds the reflections `node` shows, each followed by its own, and the steps that draw them
// around the node's own view: for each stencil mirror, mark, its subtree, surface; for each
// texture mirror, its target, its subtree, its resolve, its surface. The view's objects come
// before or after them (viewOrder), its sky and blended parts last.
void planReflections(FramePlan& plan, const Scene& scene, const RenderOptions& options, int node) {
    // A copy: plan.nodes grows below, which would move the parent's view away.
    const View view = plan.nodes[static_cast<std::size_t>(node)].view;
    const PlanNode parent_node = plan.nodes[static_cast<std::size_t>(node)];
    const bool objects_first = viewOrder(options, plan.nodes.front().kind) == ViewOrder::ObjectsBeforeMirrors;
    if (objects_first) plan.steps.push_back({PlanStep::Op::DrawView, node});
    // The stencil counts levels in 8 bits; the scene loader caps max_depth well below that.
    if (options.reflections && view.level < options.max_depth) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Object& object = scene.objects[i];
            if (!object.mirror || static_cast<int>(i) == view.hidden_object) continue;
            if (options.cull && !boxMayBeVisible(scene.objectBounds(object), object.modelMatrix(),
                                                 view.cull_planes.data(), static_cast<int>(view.cull_planes.size())))
                continue;
            ScreenRect rect = mirrorScreenRect(worldTriangles(scene, object), view).intersect(view.scissor);
            if (rect.empty()) continue;
            const bool texture = object.mirror->method == MirrorMethod::Texture;
            // Without the stencil nothing confines the reflection: it covers the whole view.
            if (!options.stencil && !texture) rect = {0, 0, view.width, view.height};
            std::optional<View> reflected = reflectThrough(view, object.worldMirrorPlane(), object.mirror->two_sided,
                                                           static_cast<int>(i), rect, options);
            if (!reflected) continue;  // seen from behind: drawn as its base material by the view

            PlanNode child;
            child.mirror = static_cast<int>(i);
            child.rect = rect;
            child.parent = node;
            const int index = static_cast<int>(plan.nodes.size());
            if (texture) {
                child.kind = NodeKind::TextureMirror;
                child.texture_rect = guardedRect(rect, object.mirror->guard_band);
                child.view = textureMirrorView(*reflected, view, child.texture_rect, object.mirror->resolution_scale,
                                               options);
                child.target = {PlanTarget::Kind::MirrorTexture, -1, -1, textureNodes(plan)};
                child.target_node = index;
                child.stencil_level = 0;
            } else {
                child.kind = NodeKind::StencilMirror;
                child.view = std::move(*reflected);
                child.target = parent_node.target;
                child.target_node = parent_node.target_node;
                child.stencil_level = parent_node.stencil_level + 1;
            }
            plan.nodes.push_back(std::move(child));
            plan.nodes[static_cast<std::size_t>(node)].children.push_back(index);

            if (texture) {
                plan.steps.push_back({PlanStep::Op::BeginTarget, index});
                planReflections(plan, scene, options, index);
                plan.steps.push_back({PlanStep::Op::ResolveReflection, index});
                plan.steps.push_back({PlanStep::Op::TextureSurface, index});
            } else {
                plan.steps.push_back({PlanStep::Op::MarkMirror, index});
                // The stencil levels debug view leaves earlier siblings at L+1, which the reset
                // (stencil == L+1) also covers: kept whole there, so that the view is as it was.
                // Without the scissor (whose saving that switch measures) a reset is whole too.
                PlanNode& planned = plan.nodes.back();
                if (options.stencil) {
                    const ScreenRect behind = depthResetRect(scene, view, static_cast<int>(i), rect);
                    const bool whole = options.debug_view == DebugView::StencilLevels ||
                                       (!options.scissor && !behind.empty());
                    planned.depth_reset_rect = whole ? rect : behind;
                }
                if (!planned.depth_reset_rect.empty()) plan.steps.push_back({PlanStep::Op::ResetMirrorDepth, index});
                planReflections(plan, scene, options, index);
                plan.steps.push_back({PlanStep::Op::MirrorSurface, index});
            }
        }
    }
    if (!objects_first) plan.steps.push_back({PlanStep::Op::DrawView, node});
    plan.steps.push_back({PlanStep::Op::FinishView, node});
}

}  // namespace

bool screenSpaceReflectionsOn(const RenderOptions& options) { return options.ssr && options.reflections; }

ViewOrder viewOrder(const RenderOptions& options, NodeKind root) {
    // Probe faces write no SSR inputs.
    const bool ssr_inputs = root == NodeKind::Camera && screenSpaceReflectionsOn(options);
    return options.stencil && !ssr_inputs ? ViewOrder::ObjectsBeforeMirrors : ViewOrder::MirrorsBeforeObjects;
}

int FramePlan::reflectionCount() const {
    return static_cast<int>(std::count_if(nodes.begin(), nodes.end(), [](const PlanNode& n) {
        return n.kind == NodeKind::StencilMirror || n.kind == NodeKind::TextureMirror;
    }));
}

int FramePlan::textureCount() const { return textureNodes(*this); }

int FramePlan::passCount(const Scene& scene) const {
    int passes = 0;
    for (const PlanStep& s : steps) {
        switch (s.op) {
            case PlanStep::Op::DrawView: passes += 1; break;
            case PlanStep::Op::MirrorSurface: passes += 2; break;  // with its mark
            case PlanStep::Op::ResetMirrorDepth: passes += 1; break;
            case PlanStep::Op::TextureSurface: passes += 1; break;
            case PlanStep::Op::ResolveReflection: {
                const Mirror& m = *scene.objects.at(std::size_t(nodes[std::size_t(s.node)].mirror)).mirror;
                // The resolve; with roughness, the radii, (their average,) and two blur passes.
                passes += 1 + (m.roughness > 0.0f ? 3 + (m.blur == MirrorBlur::Uniform ? 1 : 0) : 0);
                break;
            }
            case PlanStep::Op::BeginTarget:
            case PlanStep::Op::MarkMirror:
            case PlanStep::Op::FinishView: break;  // the sky and blended parts count with the view
        }
    }
    return passes;
}

ScreenRect depthResetRect(const Scene& scene, const View& parent, int mirror, const ScreenRect& rect) {
    Plane plane = scene.objects.at(static_cast<std::size_t>(mirror)).worldMirrorPlane();
    if (plane.signedDistance(parent.virtual_eye) < 0.0f) plane.normal = -plane.normal;
    // In front by a margin relative to the distance r from the eye, ten times a 24-bit depth
    // buffer's relative resolution (r/near · 2^-24) at r = 1,700 near distances: an object
    // nearly on the plane, whose pixels depth rounding could mark, keeps the reset.
    constexpr float kMargin = 1e-3f;
    // The box's faces, as corner indices (Aabb::corner).
    constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    const glm::mat4 to_clip = parent.worldToClip();
    ScreenRect pixels;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const int index = static_cast<int>(i);
        if (index == mirror || index == parent.hidden_object) continue;  // neither is drawn in `parent` first
        const Aabb box = scene.objectBounds(object);
        if (box.empty()) continue;
        const glm::mat4 model = object.modelMatrix();
        // Outside the parent's frustum (through its scissor) it draws nothing there.
        if (!boxMayBeVisible(box, model, parent.cull_planes.data(), static_cast<int>(parent.cull_planes.size())))
            continue;
        glm::vec3 corners[8];
        bool behind = false;
        for (int c = 0; c < 8; ++c) {
            corners[c] = glm::vec3(model * glm::vec4(box.corner(c), 1.0f));
            behind |= plane.signedDistance(corners[c]) <= kMargin * glm::length(corners[c] - parent.virtual_eye);
        }
        if (!behind) continue;
        // Its fragments lie inside its box's faces on screen (clipped at the near plane).
        for (const auto& face : kFaces) {
            const glm::vec3 quad[4] = {corners[face[0]], corners[face[1]], corners[face[2]], corners[face[3]]};
            pixels = pixels.unite(projectedBounds(quad, 4, to_clip, parent.width, parent.height).intersect(rect));
        }
    }
    return pixels;
}

std::vector<bool> FramePlan::mirrorsDrawnBy(int node, std::size_t object_count) const {
    std::vector<bool> drawn(object_count, false);
    for (int child : nodes[static_cast<std::size_t>(node)].children)
        drawn[static_cast<std::size_t>(nodes[static_cast<std::size_t>(child)].mirror)] = true;
    return drawn;
}

void planView(FramePlan& plan, const Scene& scene, const RenderOptions& options, NodeKind kind, const View& root,
              PlanTarget target) {
    PlanNode node;
    node.kind = kind;
    node.view = root;
    node.target = target;
    const int index = static_cast<int>(plan.nodes.size());
    node.target_node = index;
    plan.nodes.push_back(std::move(node));
    plan.steps.push_back({PlanStep::Op::BeginTarget, index});
    planReflections(plan, scene, options, index);
}

FramePlan planCamera(const Scene& scene, int width, int height) {
    FramePlan plan;
    planView(plan, scene, scene.render, NodeKind::Camera, cameraView(scene.camera, width, height), {});
    return plan;
}

FramePlan planProbeFaces(const Scene& scene, int probe_object, unsigned faces) {
    FramePlan plan;
    const Object& object = scene.objects.at(static_cast<std::size_t>(probe_object));
    const Probe& probe = *object.probe;
    for (int face = 0; face < 6; ++face) {
        if (!(faces & (1u << face))) continue;
        View v = cubeFaceView(scene.worldCentre(object), face, probe.resolution, probe.near, probe.far);
        v.hidden_object = probe_object;  // a probe never sees its own object
        planView(plan, scene, scene.render, NodeKind::ProbeFace, v, {PlanTarget::Kind::ProbeFace, probe_object, face});
    }
    return plan;
}

std::vector<glm::vec3> worldTriangles(const Scene& scene, const Object& object) {
    std::vector<glm::vec3> out;
    const glm::mat4 model = object.modelMatrix();
    for (const MeshPart& part : object.parts) {
        const Mesh& mesh = scene.meshes.at(part.mesh);
        const glm::mat4 m = model * part.local;
        for (std::uint32_t i : mesh.indices) out.push_back(glm::vec3(m * glm::vec4(mesh.vertices[i].position, 1.0f)));
    }
    return out;
}

}  // namespace speculum
