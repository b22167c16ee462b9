// Oblique near-plane clipping, screen bounds of mirrors, and frustum culling.
#include "math/projection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_access.hpp>

#include "util/assert.hpp"

namespace speculum {

namespace {
float sign(float v) { return v > 0.0f ? 1.0f : (v < 0.0f ? -1.0f : 0.0f); }
}  // namespace

glm::mat4 obliqueProjection(const glm::mat4& projection, const glm::vec4& c) {
    // Lengyel 2005, with M[row][col] written as glm's m[col][row]. q is the clip-space corner
    // opposite the plane, taken back to view space; the third row becomes c·(2/(c·q)) − row 4.
    glm::mat4 m = projection;
    SPECULUM_ASSERT(m[2][3] == -1.0f && m[3][2] != 0.0f && m[3][3] == 0.0f,
                    "obliqueProjection takes an OpenGL perspective projection (glm::perspective)");
    glm::vec4 q;
    q.x = (sign(c.x) + m[2][0]) / m[0][0];
    q.y = (sign(c.y) + m[2][1]) / m[1][1];
    q.z = -1.0f;
    q.w = (1.0f + m[2][2]) / m[3][2];
    const glm::vec4 scaled = c * (2.0f / glm::dot(c, q));
    const glm::vec4 row4 = glm::row(m, 3);
    return glm::row(m, 2, scaled - row4);
}

ScreenRect ScreenRect::intersect(const ScreenRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

ScreenRect ScreenRect::unite(const ScreenRect& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

ScreenRect projectedBounds(const glm::vec3* points, int count, const glm::mat4& view_projection,
                           int viewport_width, int viewport_height) {
    std::vector<glm::vec4> clip(count);
    for (int i = 0; i < count; ++i) clip[i] = view_projection * glm::vec4(points[i], 1.0f);

    // Sutherland–Hodgman against the near plane z >= -w; what is behind the eye cannot be
    // projected, and a polygon crossing the eye plane has unbounded screen extent otherwise.
    std::vector<glm::vec4> kept;
    for (int i = 0; i < count; ++i) {
        const glm::vec4& a = clip[i];
        const glm::vec4& b = clip[(i + 1) % count];
        const float da = a.z + a.w, db = b.z + b.w;
        if (da >= 0.0f) kept.push_back(a);
        if ((da >= 0.0f) != (db >= 0.0f)) kept.push_back(a + (b - a) * (da / (da - db)));
    }
    if (kept.empty()) return {};

    float minx = 1e30f, miny = 1e30f, maxx = -1e30f, maxy = -1e30f;
    for (const glm::vec4& p : kept) {
        const float w = std::max(p.w, 1e-6f);
        minx = std::min(minx, p.x / w);
        maxx = std::max(maxx, p.x / w);
        miny = std::min(miny, p.y / w);
        maxy = std::max(maxy, p.y / w);
    }
    // NDC to window coordinates, rounded outwards so that no covered pixel is lost.
    auto to_x = [&](float ndc) { return (std::clamp(ndc, -1.0f, 1.0f) * 0.5f + 0.5f) * viewport_width; };
    auto to_y = [&](float ndc) { return (std::clamp(ndc, -1.0f, 1.0f) * 0.5f + 0.5f) * viewport_height; };
    ScreenRect r{static_cast<int>(std::floor(to_x(minx))), static_cast<int>(std::floor(to_y(miny))),
                 static_cast<int>(std::ceil(to_x(maxx))), static_cast<int>(std::ceil(to_y(maxy)))};
    return r.intersect({0, 0, viewport_width, viewport_height});
}

glm::mat4 subRectProjection(const ScreenRect& rect, int viewport_width, int viewport_height) {
    SPECULUM_ASSERT(!rect.empty() && viewport_width > 0 && viewport_height > 0,
                    "the frustum through an empty rectangle is degenerate: cull empty mirrors first");
    const float x0 = 2.0f * rect.x0 / viewport_width - 1.0f;
    const float x1 = 2.0f * rect.x1 / viewport_width - 1.0f;
    const float y0 = 2.0f * rect.y0 / viewport_height - 1.0f;
    const float y1 = 2.0f * rect.y1 / viewport_height - 1.0f;
    // x' = sx·x + tx·w (and likewise y): scaling after the projection, before the divide by w,
    // so the translation sits in the w column.
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (x1 - x0);
    m[1][1] = 2.0f / (y1 - y0);
    m[3][0] = -(x1 + x0) / (x1 - x0);
    m[3][1] = -(y1 + y0) / (y1 - y0);
    return m;
}

Frustum frustumPlanes(const glm::mat4& vp) {
    const glm::vec4 r0 = glm::row(vp, 0), r1 = glm::row(vp, 1), r2 = glm::row(vp, 2),
                    r3 = glm::row(vp, 3);
    return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

bool boxMayBeVisible(const Aabb& box, const glm::mat4& model, const glm::vec4* planes, int count) {
    if (box.empty()) return false;
    for (int i = 0; i < count; ++i) {
        // The plane in object space; test the box corner farthest along its normal.
        const glm::vec4 p = planes[i] * model;
        const glm::vec3 corner{p.x >= 0 ? box.max.x : box.min.x, p.y >= 0 ? box.max.y : box.min.y,
                               p.z >= 0 ? box.max.z : box.min.z};
        if (glm::dot(glm::vec3(p), corner) + p.w < 0.0f) return false;
    }
    return true;
}

}  // namespace speculum
