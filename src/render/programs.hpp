// Every shader program the renderer uses, compiled on first use.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>

#include "gl/program.hpp"
#include "speculum/scene.hpp"
#include "shaders/common.glsl"

namespace speculum {

// Where a pass draws. Every pass writes linear radiance (RGBA16F), blended and filtered
// linearly; the image gets the display transform once, at the end (shaders/display.frag).
// DisplayedImage: a frame whose camera view is all there is (one sample, no reflection drawn,
// nothing blended, no SSR) writes the display transform's output straight into the displayed
// image, as three.js does when nothing follows the scene: the same pixels, without a
// full-screen radiance target to clear, store and read again (4.5 of an 18 ms frame at
// 1280x720 on llvmpipe).
enum class Output { Image, DisplayedImage, ProbeFace };

// The programs built from mesh.frag, by the pass that draws with them.
enum class SurfaceKind {
    Plain,          // objects in a view
    Layered,        // objects in all six faces of a probe at once (single-pass cube capture)
    MirrorSurface,  // a stencil mirror's surface over its reflection (dual-source blending)
    MirrorTexture,  // a texture mirror's surface, reading its reflection texture
    SsrGbuffer,     // Plain in the camera's view with render.ssr: also writes SSR's inputs
};

// What a part's material and environment need of mesh.frag, compiled in rather than switched
// by uniforms: llvmpipe executes the code a uniform `if` skips (texture reads included), and
// an unused `discard` turns off its early depth test. Measured on the 50k-triangle knot at
// 1280x720: the scene pass 1.8x faster with these as variants.
namespace surface_feature {
inline constexpr unsigned kBaseColorMap = 1u << 0;          // BASE_COLOR_MAP
inline constexpr unsigned kMetallicRoughnessMap = 1u << 1;  // METALLIC_ROUGHNESS_MAP
inline constexpr unsigned kNormalMap = 1u << 2;             // NORMAL_MAP
inline constexpr unsigned kEmissiveMap = 1u << 3;           // EMISSIVE_MAP
inline constexpr unsigned kOcclusionMap = 1u << 4;          // OCCLUSION_MAP
inline constexpr unsigned kAlphaMask = 1u << 5;             // ALPHA_MASK: glTF MASK's discard
inline constexpr unsigned kClearcoat = 1u << 6;             // CLEARCOAT: KHR_materials_clearcoat
inline constexpr unsigned kUnlit = 1u << 7;                 // UNLIT: KHR_materials_unlit
inline constexpr unsigned kEnvironmentCube = 1u << 8;       // ENVIRONMENT_CUBE: a cube, not a colour
inline constexpr unsigned kBoxProjection = 1u << 9;         // BOX_PROJECTION: parallax-corrected probe
inline constexpr unsigned kSpecularMaps = 1u << 10;         // SPECULAR_MAPS: KHR_materials_specular's textures
inline constexpr unsigned kDisplayOut = 1u << 11;           // DISPLAY_OUT: tone mapped output (Output::DisplayedImage)
inline constexpr unsigned kVertexColor = 1u << 12;          // VERTEX_COLOR: COLOR_0 not all white
// FLAT_MATERIAL: the material's constants read per vertex and passed to the fragments flat.
// llvmpipe (Mesa 22) loads each uniform component again on every fragment: on the knot scene's
// floor alone (2 triangles, 177k pixels at 1280x720, callgrind) one vec3 uniform cost 1.6 M
// instructions a frame and the same value flat 0.2 M; all eleven flat took the floor's frame
// from 36.7 M to 27.8 M. A flat input costs every vertex and triangle on llvmpipe's one vertex
// thread instead, which the 50k-triangle knot (about 4 pixels a triangle) paid for: 4 % slower.
// So it is chosen for meshes with few triangles (kFlatMaterialMaxTriangles,
// render/draw_context.hpp). The values are the uniforms' own, so the images are the same.
inline constexpr unsigned kFlatMaterial = 1u << 13;
inline constexpr int kCount = 14;
}  // namespace surface_feature

enum class ProgramId {
    ReflectionRadius,      // a rough texture mirror's blur: radii from depth
    ReflectionAverage,     // their mean (uniform blur)
    ReflectionDownsample,  // the blur's pyramid: colour averaged, radius the minimum
    ReflectionBlur,        // the separable blur
    DepthOnly,             // depth and stencil (mirror marks under a sky cube, opaque shadow casters)
    DepthBackground,       // DepthOnly writing the view's background colour (mirror marks)
    DepthFar,              // at the far plane, the background colour where written (mirror depth resets)
    Skybox,
    SkyboxDisplayed,       // Skybox with the display transform (Output::DisplayedImage)
    SkyboxLayered,
    Display,               // one sample's radiance through the display transform (display(1))
    CubeConvert,           // environment images into a radiance cube map
    Prefilter,             // GGX prefiltering of a radiance cube map (Programs::prefilter)
    CubeDownsample,        // one level of a radiance cube map's mip chain from a level below it
    DebugColor,            // a flat colour blended over the image (debug views)
    DebugLines,            // coloured lines in world space (debug views)
    DepthAlphaTest,        // shadow casters of MASK and BLEND parts: cut by their alpha
    SsrPyramid,            // one level of the Hi-Z (min-depth) pyramid from the level below
    SsrTrace,              // the Hi-Z ray march: reflected radiance and confidence
    SsrResolve,            // the traced reflection swapped for the fallback, or the source view
    Count,
};

// Programs that draw meshes are built for a number of clip planes, the view's
// (View::clipPlaneCount, mesh.vert's CLIP_PLANES), and surfaces for the scene's lights (mesh.frag's
// LIGHT_COUNT and LIGHT_POSITIONAL): compiled in, since llvmpipe cannot unroll a loop to a
// uniform count and runs both sides of a branch on a uniform light kind. The knot's plain frame
// at 1280x720 (llvmpipe on one thread, LP_NUM_THREADS=0, under callgrind, no shader cache): 164 M
// instructions with a loop to the view block's counts, 124 M with both counts compiled in
// (Schlick's power by multiplication too), 120 M with the per-draw matrices and the vertex colour
// variant (mesh.vert, mesh.frag), 111 M with the light kinds.
class Programs {
public:
    // `clip_planes` counts for the programs that draw meshes (DepthOnly, DepthBackground,
    // DepthFar, DepthAlphaTest) and is ignored by the others.
    const gl::Program& get(ProgramId id, int clip_planes = 0);
    // mesh.frag for `kind` with `features` (surface_feature bits), in its SHADOWS variant while
    // shadows are on. Features a kind does not use are ignored (a mirror's surface is opaque
    // and uncoated), and so are clip planes in a layered (probe) draw.
    const gl::Program& surface(SurfaceKind kind, unsigned features, int clip_planes);
    // The display transform over radiance of `samples` per pixel (display.frag, its SAMPLES
    // variant for more than one: they are averaged first).
    const gl::Program& display(int samples);
    // GGX prefiltering with `sample_count` samples (1 ... gpu::kMaxPrefilterSamples), compiled in
    // (prefilter.frag's SAMPLE_COUNT).
    const gl::Program& prefilter(int sample_count);
    // One level of a radiance cube's mip chain from a level `factor` = 2^(L−S) times larger
    // (cube_downsample.frag's FACTOR, compiled in).
    const gl::Program& cubeDownsample(int factor);
    // Whether this frame's surfaces read shadow maps (render.shadows), set before any pass.
    void setShadows(bool on) { shadows_ = on; }
    // The scene's lights this frame (the first gpu::kMaxLights, as the view block holds them):
    // how many, and which are positional (point and spot) rather than directional. Set before
    // any pass.
    void setLights(const std::vector<Light>& lights);

private:
    static constexpr std::size_t kClipCounts = gpu::kMaxClipPlanes + 1;  // 0 ... kMaxClipPlanes
    std::array<std::array<std::optional<gl::Program>, kClipCounts>, static_cast<std::size_t>(ProgramId::Count)>
        programs_;
    // By kind, features, shadows, lights and clip planes (node-stable).
    std::unordered_map<std::uint64_t, gl::Program> surfaces_;
    // `id` with `define` set to `count` (display.frag's SAMPLES, prefilter.frag's SAMPLE_COUNT,
    // cube_downsample.frag's FACTOR),
    // compiled on first use of each count.
    const gl::Program& counted(ProgramId id, const char* define, int count);
    std::map<std::pair<ProgramId, int>, gl::Program> counted_;  // node-stable
    bool shadows_ = false;
    int light_count_ = 0;
    unsigned positional_lights_ = 0;  // bit i: light i is a point or spot light
};

}  // namespace speculum
