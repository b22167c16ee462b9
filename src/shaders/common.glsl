// Constants and the uniform block shared by C++ (src/render) and every shader. The library
// prepends this file to each shader after "#version"; C++ includes it directly.
#ifdef __cplusplus
#pragma once
#include <glm/glm.hpp>
namespace speculum::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using ivec4 = glm::ivec4;
#define SPECULUM_CONST inline constexpr int
#else
#define SPECULUM_CONST const int
#endif

SPECULUM_CONST kMaxLights = 8;
SPECULUM_CONST kMaxClipPlanes = 8;  // the minimum GL_MAX_CLIP_DISTANCES of GL 4.5
SPECULUM_CONST kViewBlockBinding = 0;
SPECULUM_CONST kBaseColorUnit = 0;
SPECULUM_CONST kMetallicRoughnessUnit = 1;

// One per view: the camera, or a reflection of it through a chain of mirrors. Geometry is drawn
// through V · R (the textbook's reflected modelview): R takes world space into the mirror world,
// where shading happens, so the lights given here are in mirror-world space too.
#ifdef __cplusplus
struct ViewBlock {
#else
layout(std140, binding = 0) uniform ViewBlock {
#endif
    mat4 view_projection;              // P · V
    mat4 reflection;                   // R = R1 · R2 ··· Rk (identity for the camera's view)
    vec4 eye_position;                 // xyz: the real eye (the mirror world is seen from it)
    vec4 ambient;                      // rgb: ambient light
    vec4 clip_planes[kMaxClipPlanes];  // world space (before R), kept where dot(plane, x) >= 0
    vec4 light_position[kMaxLights];   // w = 1: point light position; w = 0: direction to it
    vec4 light_color[kMaxLights];      // rgb: colour × intensity
    ivec4 counts;                      // x: lights, y: clip planes
#ifdef __cplusplus
};
static_assert(sizeof(ViewBlock) == 2 * 64 + 2 * 16 + (kMaxClipPlanes + 2 * kMaxLights) * 16 + 16,
              "ViewBlock must match the std140 layout of the GLSL block");
}  // namespace speculum::gpu
#else
} view_block;
#endif
