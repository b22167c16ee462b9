// Views through chains of mirrors: reflection matrices concatenated (SIGGRAPH '99 Advanced OpenGL
// course notes, interreflections), clip planes pulled back through the chain, oblique near planes.
#include "render/view.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math/plane.hpp"
#include "math/reflection.hpp"
#include "shaders/common.glsl"

namespace speculum {

std::vector<glm::vec4> View::clipDistancePlanes() const {
    std::vector<glm::vec4> planes = mirror_planes;
    if (oblique && !planes.empty()) planes.pop_back();  // the projection clips the innermost one
    return planes;
}

int View::clipPlaneCount() const {
    const int count = static_cast<int>(mirror_planes.size()) - (oblique && !mirror_planes.empty() ? 1 : 0);
    return std::min(count, gpu::kMaxClipPlanes);  // the view block's room (draw_context.cpp)
}

View cameraView(const Camera& camera, int width, int height) {
    View v;
    v.width = width;
    v.height = height;
    v.view = glm::lookAt(camera.position, camera.target, camera.up);
    v.projection = glm::perspective(glm::radians(camera.fov_y_deg),
                                    static_cast<float>(width) / static_cast<float>(height), camera.near,
                                    camera.far);
    v.camera_projection = v.projection;
    v.eye = v.virtual_eye = camera.position;
    v.scissor = {0, 0, width, height};
    const Frustum f = frustumPlanes(v.worldToClip());
    v.cull_planes.assign(f.begin(), f.end());
    return v;
}

View squareView(const glm::mat4& view, const glm::mat4& projection, glm::vec3 eye, int size) {
    View v;
    v.width = v.height = size;
    v.view = view;
    v.projection = v.camera_projection = projection;
    v.eye = v.virtual_eye = eye;
    v.scissor = {0, 0, size, size};
    const Frustum f = frustumPlanes(v.worldToClip());
    v.cull_planes.assign(f.begin(), f.end());
    return v;
}

View cubeFaceView(glm::vec3 centre, int face, int size, float near, float far) {
    static const glm::vec3 look[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    return squareView(glm::lookAt(centre, centre + look[face], up[face]),
                      glm::perspective(glm::radians(90.0f), 1.0f, near, far), centre, size);
}

std::optional<View> reflectThrough(const View& parent, const Plane& mirror_plane, bool two_sided,
                                   int mirror_object, const ScreenRect& rect,
                                   const RenderOptions& options) {
    // Which side the eye is on, as this level sees it; the plane's front becomes that side.
    const float side = mirror_plane.signedDistance(parent.virtual_eye);
    if (std::abs(side) < 1e-6f) return std::nullopt;
    Plane plane = mirror_plane;
    if (side < 0.0f) {
        if (!two_sided) return std::nullopt;
        plane.normal = -plane.normal;  // a two-sided mirror reflects towards whichever side the eye is
    }

    const glm::mat4 r = reflectionMatrix(plane);
    View child = parent;
    child.level = parent.level + 1;
    child.hidden_object = mirror_object;
    child.reflection = parent.reflection * r;
    child.virtual_eye = glm::vec3(r * glm::vec4(parent.virtual_eye, 1.0f));
    child.scissor = rect;
    child.oblique = false;
    child.projection = parent.camera_projection;

    child.mirror_planes.clear();
    if (options.clip_plane) {
        // A point x is seen through the chain if R(x) lies in front of every outer mirror:
        // pull each outer plane back through this mirror (plane · R), then add this mirror's.
        for (const glm::vec4& p : parent.mirror_planes) child.mirror_planes.push_back(pullBackPlane(p, r));
        child.mirror_planes.push_back(plane.equation());
        if (options.clip_mode == ClipMode::Oblique) {
            // The mirror plane in the reflected view's eye space: e = V·R·x, so C = p · (V·R)⁻¹.
            const glm::vec4 c = pullBackPlane(plane.equation(), glm::inverse(child.view * child.reflection));
            child.projection = obliqueProjection(parent.camera_projection, c);
            child.oblique = true;
        }
    }

    // Cull against the frustum through the mirror's screen rectangle, and behind the mirror.
    const Frustum f = frustumPlanes(subRectProjection(rect, parent.width, parent.height) * child.worldToClip());
    child.cull_planes.assign(f.begin(), f.end());
    if (options.clip_plane) child.cull_planes.push_back(plane.equation());
    return child;
}

View textureMirrorView(const View& reflected, const View& parent, const ScreenRect& covered, float scale,
                       const RenderOptions& options) {
    View t = reflected;
    // Scaling x and y after the projection leaves z and w, so an oblique near plane still clips
    // at the mirror; and the texture's pixel (i + ½)/scale lands on the parent's pixel centre.
    const glm::mat4 narrow = subRectProjection(covered, parent.width, parent.height);
    t.projection = narrow * reflected.projection;
    t.camera_projection = narrow * parent.camera_projection;
    t.width = std::max(1, static_cast<int>(std::ceil(static_cast<float>(covered.width()) * scale)));
    t.height = std::max(1, static_cast<int>(std::ceil(static_cast<float>(covered.height()) * scale)));
    t.scissor = {0, 0, t.width, t.height};
    const Frustum f = frustumPlanes(t.worldToClip());
    t.cull_planes.assign(f.begin(), f.end());
    if (options.clip_plane && !t.mirror_planes.empty()) t.cull_planes.push_back(t.mirror_planes.back());
    return t;
}

ScreenRect mirrorScreenRect(const std::vector<glm::vec3>& tris, const View& view) {
    const glm::mat4 to_clip = view.worldToClip();
    ScreenRect bounds;
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3)
        bounds = bounds.unite(projectedBounds(&tris[i], 3, to_clip, view.width, view.height));
    return bounds;
}

}  // namespace speculum
