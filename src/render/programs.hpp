// Every shader program the renderer uses, compiled on first use.
#pragma once

#include <array>
#include <optional>

#include "gl/program.hpp"

namespace speculum {

// Where a pass draws. Every pass writes linear radiance (RGBA16F), blended and filtered
// linearly; the image gets the display transform once, at the end (shaders/display.frag).
enum class Output { Image, ProbeFace };

enum class ProgramId {
    Surface,
    SurfaceLayered,        // single-pass cube capture
    SurfaceClearcoat,      // Surface for coated parts (KHR_materials_clearcoat)
    SurfaceLayeredClearcoat,
    MirrorSurface,
    MirrorTexture,         // a texture mirror's surface, reading its reflection texture
    ReflectionRadius,      // a rough texture mirror's blur: radii from depth
    ReflectionAverage,     // their mean (uniform blur)
    ReflectionDownsample,  // the blur's pyramid: colour averaged, radius the minimum
    ReflectionBlur,        // the separable blur
    DepthOnly,
    DepthFar,
    Skybox,
    SkyboxLayered,
    Display,               // the resolved radiance through the display transform
    CubeConvert,           // environment images into a radiance cube map
    Prefilter,             // GGX prefiltering of a radiance cube map
    DebugColor,            // a flat colour blended over the image (debug views)
    DebugLines,            // coloured lines in world space (debug views)
    SurfaceSsrGbuffer,     // Surface for the camera's scene pass with render.ssr: also SSR's inputs
    SurfaceClearcoatSsrGbuffer,
    SsrPyramid,            // one level of the Hi-Z (min-depth) pyramid from the level below
    SsrTrace,              // the Hi-Z ray march: reflected radiance and confidence
    SsrResolve,            // the traced reflection swapped for the fallback, or the source view
    Count,
};

class Programs {
public:
    // The program `id`; the surface programs in their SHADOWS variant while shadows are on.
    const gl::Program& get(ProgramId id);
    // Whether this frame's surfaces read shadow maps (render.shadows), set before any pass.
    void setShadows(bool on) { shadows_ = on; }

private:
    using Slots = std::array<std::optional<gl::Program>, static_cast<std::size_t>(ProgramId::Count)>;
    std::array<Slots, 2> programs_;  // without, with shadows
    bool shadows_ = false;
};

}  // namespace speculum
