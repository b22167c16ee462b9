// Dynamic reflection probes: the scene rendered from an object's centre into a cube map through
// a framebuffer object, one pass per face or one layered pass for all six, then prefiltered.
#pragma once

#include <optional>

#include <string>
#include <vector>

#include "render/cube_maps.hpp"
#include "render/draw_context.hpp"

namespace speculum {

struct ProbeState {
    int object = -1;
    int resolution = 0;
    RadianceCube cube;
    gl::Renderbuffer depth;   // six-pass: one face's depth and stencil (planar mirrors need it)
    gl::Texture depth_cube;   // layered: depth for all six faces
    gl::Framebuffer framebuffer;
    bool valid = false;       // rendered at least once
    int next_face = 0;        // round robin
    unsigned levels_ready = 0;  // prefiltered levels (bit i) valid on all six faces
};

// Which faces to render this frame (bit i: face i), and advances the round robin.
unsigned facesToUpdate(ProbeState& state, ProbeUpdate update);

// The prefiltered levels (bit i: level i) an object's materials can sample from a cube with
// `levels` levels: level 0, those its roughest material reaches (roughness · (levels − 1),
// rounded up for the trilinear blend), and the roughest level when a material has a diffuse
// part (its irradiance).
unsigned levelsNeeded(const Object& object, int levels);

// Keeps one state per object with a probe, in scene order; recreates it when its resolution
// changes.
void syncProbeStates(std::vector<ProbeState>& states, const Scene& scene);

struct ProbeCaptureInput {
    const DrawContext& ctx;          // with Output::ProbeFace
    ProbeState& state;
    const Probe& probe;
    glm::vec3 centre;
    unsigned faces;
    glm::vec3 clear_radiance;        // a colour environment's radiance (the background)
};

// All six faces in one layered pass: a geometry shader picks gl_Layer from each object's face
// mask. Planar mirrors are drawn as their base surfaces (their stencil passes are per face).
void runProbeCaptureLayered(const ProbeCaptureInput& in);

// Six-pass capture, one face at a time: attaches face `face` (+X, −X, +Y, −Y, +Z, −Z) as the
// probe framebuffer's colour target, clears it and returns it. The face's plan (planProbeFaces)
// is then drawn into it like any view, planar mirrors included. Its colour is cleared to
// `clear_radiance`, or left where the face's passes write every pixel (`clear_radiance` empty).
gl::TargetState bindProbeFace(ProbeState& state, int face, std::optional<glm::vec3> clear_radiance,
                              const std::string& object_name);

}  // namespace speculum
