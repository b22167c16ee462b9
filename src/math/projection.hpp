// Projections for reflection passes: oblique near-plane clipping, and the frustum through a
// rectangle of the screen. No GL.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "speculum/geometry.hpp"

namespace speculum {

// Lengyel, "Oblique View Frustum Depth Projection and Clipping", JGD 2005: replaces the near
// plane of an OpenGL projection with `clip_plane_view` (a plane in view space, the kept side
// positive, the camera on its negative side). Far-plane depth is traded for the clip.
glm::mat4 obliqueProjection(const glm::mat4& projection, const glm::vec4& clip_plane_view);

// A pixel rectangle [x0, x1) × [y0, y1) of the viewport, y up as in GL window coordinates.
struct ScreenRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    ScreenRect intersect(const ScreenRect& o) const;
    // The smallest rectangle holding both; an empty one adds nothing.
    ScreenRect unite(const ScreenRect& o) const;
    friend bool operator==(const ScreenRect&, const ScreenRect&) = default;
};

// The bounding rectangle of a convex or concave polygon (world space) drawn through
// view_projection into a viewport, clipped against the near plane; empty when it is not in view.
ScreenRect projectedBounds(const glm::vec3* points, int count, const glm::mat4& view_projection,
                           int viewport_width, int viewport_height);

// The matrix that narrows clip space to a sub-rectangle of the viewport: applied after a
// projection, the frustum only spans `rect` (the frustum through the mirror's screen bounds).
glm::mat4 subRectProjection(const ScreenRect& rect, int viewport_width, int viewport_height);

// Six planes (a, b, c, d), inside where ax+by+cz+d >= 0, extracted from a view-projection
// (Gribb and Hartmann, "Fast Extraction of Viewing Frustum Planes", 2001).
using Frustum = std::array<glm::vec4, 6>;
Frustum frustumPlanes(const glm::mat4& view_projection);

// False when the box (under `model`) lies completely outside one of the planes.
bool boxMayBeVisible(const Aabb& local_box, const glm::mat4& model, const glm::vec4* planes,
                     int plane_count);

}  // namespace speculum
