// Shadow maps: the depth each shadow-casting light sees, drawn in world space before any view
// (in frames where it changed), and read by every view (the camera, each mirror level, each
// probe face) through one ShadowBlock. A shadow is where the world is, so a reflected shadow
// falls where the mirror puts it without being drawn again.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "gl/objects.hpp"
#include "render/view.hpp"
#include "speculum/scene.hpp"

namespace speculum {

struct DrawContext;

// How one light's shadow map is drawn and read: pure math, no GL.
struct ShadowCaster {
    bool cube = false;               // point lights and wide spots: six 90° faces
    std::vector<View> views;         // one, or the cube's six faces (cubeFaceView's order)
    glm::mat4 shadow_from_world{1};  // the single view's world-to-clip (not for cubes)
    float normal_offset = 0.0f;      // world units; per unit of distance where `perspective`
    bool perspective = false;
    float near = 0.0f, far = 0.0f;   // the projection's depth range (cube lookups need it)
};

// Spots wider than this (half angle) are shadowed through a cube: one perspective map this wide
// already spends most of its texels at the edges.
inline constexpr float kWidestSpotMapDeg = 60.0f;

// The caster of `light` over the world-space box `bounds` of what can cast or receive shadows,
// its 2D map `size` texels square (a cube face `size` / 2). Directional lights get an orthographic
// map fitted to the box as the light sees it; spot lights a perspective map over their cone;
// point lights a cube reaching the box's farthest corner (or the light's range). Nullopt when
// the box is empty or, for a positional light, every corner is at its position.
std::optional<ShadowCaster> shadowCaster(const Light& light, const Aabb& bounds, int size);

// The world-space box of the objects that cast shadows (lit, not unlit ones) and receive them.
Aabb shadowBounds(const Scene& scene);

// Every value that a frame's shadow draws read, as 32-bit words (floats by their bits): the
// casters' views, each object's matrix and bounds, each part's mesh, matrix and alpha test,
// and the meshes' upload generation. Frames with equal inputs draw equal maps.
class ShadowInputs {
public:
    void add(std::uint32_t word) { words_.push_back(word); }
    void add(int value) { add(static_cast<std::uint32_t>(value)); }
    void add(float value) { add(std::bit_cast<std::uint32_t>(value)); }
    template <glm::length_t N>
    void add(const glm::vec<N, float>& v) {
        for (glm::length_t i = 0; i < N; ++i) add(v[i]);
    }
    template <glm::length_t C, glm::length_t R>
    void add(const glm::mat<C, R, float>& m) {
        for (glm::length_t c = 0; c < C; ++c) add(m[c]);
    }
    bool operator==(const ShadowInputs&) const = default;

private:
    std::vector<std::uint32_t> words_;
};

// What `casters` (light index, caster) draw from `scene` with meshes of `mesh_generation`.
ShadowInputs shadowInputs(const Scene& scene, const std::vector<std::pair<int, ShadowCaster>>& casters,
                          std::uint64_t mesh_generation);

class ShadowMaps {
public:
    // With render.shadows on, draws the map of every light with `cast_shadows` (at most
    // kMaxLights), unless the maps hold what this frame would draw (its shadowInputs equal the
    // last drawn: a static scene draws its maps once); then binds the maps and the
    // ShadowBlock, which says "no shadow" for every light when shadows are off. Whether any
    // light has a map.
    bool render(const DrawContext& ctx);
    // The maps drawn again at the next render: a frame that failed after them (a GL error)
    // may have left them wrong.
    void forget() { drawn_.reset(); }

private:
    void ensure(int size, int layers, int cubes);

    std::optional<ShadowInputs> drawn_;  // what the maps hold; none after they are reallocated

    gl::Texture maps_;   // GL_TEXTURE_2D_ARRAY, depth, one layer per 2D caster
    gl::Texture cubes_;  // GL_TEXTURE_CUBE_MAP_ARRAY, depth, six layers per cube caster
    gl::Framebuffer framebuffer_;
    gl::Buffer block_;
    int size_ = 0, layers_ = 0, cubes_count_ = 0;
};

}  // namespace speculum
