// A view of the scene: the camera's, or the camera reflected through a chain of mirrors.
// Pure math (no GL), so it is unit-tested directly.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "math/projection.hpp"
#include "speculum/options.hpp"
#include "speculum/scene.hpp"

namespace speculum {

struct View {
    int level = 0;                 // 0: the camera; k: seen through k mirrors
    int hidden_object = -1;        // the object this view looks out of (a mirror, or a probe's
                                   // own object), left out of it
    int width = 0, height = 0;     // viewport
    glm::mat4 view{1.0f};          // the camera's V
    glm::mat4 projection{1.0f};    // P, oblique when the innermost mirror clips through it
    glm::mat4 camera_projection{1.0f};  // the camera's own P
    glm::mat4 reflection{1.0f};    // R1 · R2 ··· Rk, world into the mirror world
    glm::vec3 eye{0.0f};           // the real eye
    glm::vec3 virtual_eye{0.0f};   // the eye as the world sees it here: Rk ··· R1 · eye
    // Planes of the mirrors of the chain, pulled back to world space, kept side positive,
    // innermost last. Which of them become gl_ClipDistance depends on the clip mode.
    std::vector<glm::vec4> mirror_planes;
    bool oblique = false;          // the innermost plane is the projection's near plane
    ScreenRect scissor;            // the pixels this view may touch
    std::vector<glm::vec4> cull_planes;  // world-space frustum (through `scissor`)

    glm::mat4 worldToClip() const { return projection * view * reflection; }
    // Clip-space (x, y, 1, 1) to the world-space direction of that pixel's view ray: through the
    // camera's own projection (an oblique one changes depth only) and rotation, then from the
    // mirror world back to the world (R⁻¹ = Rᵀ on directions). No divide needed: w stays > 0.
    glm::mat4 skyFromClip() const {
        return glm::mat4(glm::transpose(glm::mat3(reflection))) *
               glm::inverse(camera_projection * glm::mat4(glm::mat3(view)));
    }
    // The planes that the vertex shader clips against, and how many (mesh.vert's CLIP_PLANES).
    std::vector<glm::vec4> clipDistancePlanes() const;
    int clipPlaneCount() const;
};

View cameraView(const Camera& camera, int width, int height);

// The view onto cube face `face` (+X, −X, +Y, −Y, +Z, −Z) from `centre`: a 90° square frustum
// with the look and up vectors that make rendered faces match the OpenGL face selection table
// (+X: look +x, up −y; +Y: look +y, up +z; −Y: look −y, up −z; ±Z: look ±z, up −y).
// An unreflected view from `eye` through `view` and `projection` onto `size` × `size` pixels,
// culled against its own frustum (cube faces, shadow maps).
View squareView(const glm::mat4& view, const glm::mat4& projection, glm::vec3 eye, int size);

View cubeFaceView(glm::vec3 centre, int face, int size, float near, float far);

// The view through a mirror seen from `parent`, or nullopt when the mirror cannot reflect
// towards the eye: the eye is behind a one-sided mirror, or in its plane.
// `rect` is the mirror's screen rectangle (already within parent.scissor).
std::optional<View> reflectThrough(const View& parent, const Plane& mirror_plane, bool two_sided,
                                   int mirror_object, const ScreenRect& rect,
                                   const RenderOptions& options);

// A reflection drawn into its own texture instead of in place: `reflected` (from reflectThrough,
// seen from `parent`) narrowed to the parent's pixels `covered` (the mirror's rectangle and its
// guard band), which the texture holds at `scale` of the parent's resolution. Its own pixels,
// scissor and reflections are then the texture's.
View textureMirrorView(const View& reflected, const View& parent, const ScreenRect& covered, float scale,
                       const RenderOptions& options);

// The screen rectangle covered by a mirror's triangles (world space) in `view`.
ScreenRect mirrorScreenRect(const std::vector<glm::vec3>& world_triangles, const View& view);

}  // namespace speculum
