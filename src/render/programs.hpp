// Every shader program the renderer uses, compiled on first use.
#pragma once

#include <array>
#include <optional>

#include "gl/program.hpp"

namespace speculum {

// What a pass writes: display values (the final image, RGBA8) or radiance (probe cube maps,
// RGBA16F), which are blended and filtered linearly before they are displayed.
enum class Output { Display, Linear };

enum class ProgramId {
    Surface,
    SurfaceLinear,
    SurfaceLayered,        // single-pass cube capture (linear)
    MirrorSurface,
    MirrorSurfaceLinear,
    DepthOnly,
    DepthFar,
    Skybox,
    SkyboxLinear,
    SkyboxLayered,
    CubeConvert,           // environment images into a radiance cube map
    Prefilter,             // GGX prefiltering of a radiance cube map
    DebugColor,            // a flat colour blended over the image (debug views)
    DebugLines,            // coloured lines in world space (debug views)
    Count,
};

class Programs {
public:
    const gl::Program& get(ProgramId id);
    const gl::Program& surface(Output o) { return get(o == Output::Linear ? ProgramId::SurfaceLinear : ProgramId::Surface); }
    const gl::Program& mirrorSurface(Output o) {
        return get(o == Output::Linear ? ProgramId::MirrorSurfaceLinear : ProgramId::MirrorSurface);
    }
    const gl::Program& skybox(Output o) { return get(o == Output::Linear ? ProgramId::SkyboxLinear : ProgramId::Skybox); }

private:
    std::array<std::optional<gl::Program>, static_cast<std::size_t>(ProgramId::Count)> programs_;
};

}  // namespace speculum
