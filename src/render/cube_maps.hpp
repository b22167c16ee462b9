// Cube map resources and the passes that fill them: the environment's radiance cube from its
// images, GGX prefiltering into a mip chain, and reading faces back.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "gl/objects.hpp"
#include "render/programs.hpp"
#include "speculum/image.hpp"
#include "speculum/scene.hpp"

namespace speculum {

// A cube map texture, `levels` mip levels, with seamless filtering set up.
gl::Texture makeCubeTexture(int size, int levels, GLenum internal_format);

// Prefiltered levels for a face size: down to 4 texels a side, at most 6 (roughness 0, 0.2, ... 1).
int prefilteredLevels(int size);

inline constexpr unsigned kAllCubeFaces = 0x3F;  // bit i: face i

// A radiance cube map and its GGX-prefiltered copy (level i for roughness i / (levels − 1)).
struct RadianceCube {
    int size = 0;
    int levels = 0;
    gl::Texture radiance;     // RGBA16F, full mip chain (the prefilter samples it from its lowest level up)
    gl::Texture radiance_faces;  // `radiance` seen as a 2D array of its faces, which its chain is built from
    gl::Texture prefiltered;  // RGBA16F, `levels` levels
    // The level the radiance chain was last built from, for every face (−1: never built), and
    // the faces whose level 0 was written since (bit i: face i). A face whose level 0 has not
    // changed keeps its chain while the chain starts there.
    int chain_from = -1;
    unsigned chain_stale = kAllCubeFaces;
    float maxLod() const { return static_cast<float>(levels - 1); }
};

RadianceCube makeRadianceCube(int size);

// One prefiltered level's GGX samples around the normal (prefilter.frag): with the split sum's
// v = n they are the same for every texel. `samples` holds, for those with n·l > 0, the light
// direction in the normal's frame (x along the tangent, z along n, so z = n·l, the weight) and
// in w the source level it reads; `lowest_lod` is the smallest of those levels.
struct PrefilterSamples {
    std::vector<glm::vec4> samples;
    float weight_sum = 0.0f;
    float lowest_lod = 0.0f;
};
PrefilterSamples prefilterSamples(float roughness, int count, int source_size);

// Draws into cube faces with a full-screen triangle; owns the framebuffer and the empty vertex
// array such draws need.
class CubePasses {
public:
    // The environment's images into `cube.radiance` (level 0); then prefilter().
    void convert(const Environment& environment, RadianceCube& cube, Programs& programs);
    // For the faces in `faces` (bit i: face i), the prefiltered levels in `levels` (bit i:
    // level i; level 0 is a copy) from radiance level 0, after rebuilding the radiance mip chain
    // from the lowest level their samples read (no chain where only level 0 is asked for). A
    // face's prefiltered texels gather light from its neighbours too, through the mip chain.
    // `changed`: the faces whose radiance level 0 was written since the last prefilter (by
    // default those prefiltered); where the chain starts where it did, only the faces written
    // since it was last built are drawn again.
    void prefilter(RadianceCube& cube, Programs& programs, int samples, unsigned faces = kAllCubeFaces,
                   unsigned levels = ~0u, std::optional<unsigned> changed = std::nullopt);
    // Level 0 of a cube's six faces as display images (row 0 is texel row t = 0).
    std::array<Image, 6> readFaces(const gl::Texture& cube, int size) const;
    // A vertex array with no attributes, for full-screen triangles (made on first use).
    GLuint emptyVertexArray();

private:
    // The radiance mip chain from `lowest_level` up, of the faces in `cube.chain_stale` where
    // the chain already starts there, else of all six; the levels between 0 and it are left as
    // they were (nothing reads them).
    void rebuildRadianceChain(RadianceCube& cube, Programs& programs, int lowest_level);

    gl::Framebuffer framebuffer_;
    gl::VertexArray empty_;
};

// The face size chosen for an environment's radiance cube.
int environmentCubeSize(const Environment& environment);

}  // namespace speculum
