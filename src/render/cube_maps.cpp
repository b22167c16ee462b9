// Cube map creation, conversion, GGX prefiltering and read-back.
#include "render/cube_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gl/debug.hpp"
#include "gl/framebuffer.hpp"
#include "gl/state.hpp"
#include "render/display.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"

namespace speculum {

namespace {

// Levels down to 1×1.
int fullChainLevels(int size) { return 1 + static_cast<int>(std::floor(std::log2(size))); }

}  // namespace

gl::Texture makeCubeTexture(int size, int levels, GLenum internal_format) {
    gl::Texture tex(GL_TEXTURE_CUBE_MAP);
    tex.storage(levels, internal_format, size, size);
    gl::checkAllocation("cube map (" + std::to_string(size) + " pixels a face, " + std::to_string(levels) + " levels)");
    tex.setFilter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    tex.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    tex.setMaxLevel(levels - 1);
    return tex;
}

int prefilteredLevels(int size) {
    const int to_four_texels = static_cast<int>(std::floor(std::log2(std::max(size, 4)))) - 1;
    return std::clamp(to_four_texels, 1, 6);
}

RadianceCube makeRadianceCube(int size) {
    RadianceCube cube;
    cube.size = size;
    cube.levels = prefilteredLevels(size);
    const int full_chain = fullChainLevels(size);
    cube.radiance = makeCubeTexture(size, full_chain, GL_RGBA16F);
    cube.radiance_faces = gl::Texture::viewOf(cube.radiance, GL_TEXTURE_2D_ARRAY, GL_RGBA16F, full_chain, 6);
    cube.radiance_faces.setFilter(GL_LINEAR, GL_LINEAR);  // the base level alone: the one read
    cube.radiance_faces.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    cube.prefiltered = makeCubeTexture(size, cube.levels, GL_RGBA16F);
    // Levels a material never samples are not prefiltered; they still must not hold NaNs, which
    // a zero weight (a metal's diffuse term) would not cancel.
    for (int level = 0; level < cube.levels; ++level) cube.prefiltered.clearLevel(level);
    return cube;
}

int environmentCubeSize(const Environment& environment) {
    switch (environment.kind) {
        case EnvironmentKind::Cubemap: return std::clamp(environment.faces.at(0).width, 4, 512);
        // A quarter of the panorama's width keeps its texel density around the equator.
        case EnvironmentKind::Equirect: return std::clamp(environment.equirect.width / 4, 4, 512);
        case EnvironmentKind::Color: break;
    }
    return 0;
}

GLuint CubePasses::emptyVertexArray() {
    if (!empty_) empty_ = gl::VertexArray::create();
    return empty_.id();
}

namespace {

// The radical inverse of i in base 2 (van der Corput), the second coordinate of Hammersley's
// point i of n: (i / n, radicalInverse(i)).
float radicalInverse(std::uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return static_cast<float>(static_cast<double>(bits) * 2.3283064365386963e-10);
}

// The lowest level trilinear sampling at `lod` reads, with a margin for the sampler's rounding
// of the level's fraction.
int lowestLevelRead(float lod) { return std::max(0, static_cast<int>(std::floor(lod - 1.0f / 256.0f))); }

}  // namespace

PrefilterSamples prefilterSamples(float roughness, int count, int source_size) {
    if (count < 1 || count > gpu::kMaxPrefilterSamples)
        throw Error("", "", "prefilter sample count " + std::to_string(count) + " is outside 1.." +
                                std::to_string(gpu::kMaxPrefilterSamples));
    constexpr float kPi = 3.14159265358979f;
    const float alpha = roughness * roughness;
    const float a2 = alpha * alpha;
    const float texel_solid_angle = 4.0f * kPi / (6.0f * static_cast<float>(source_size) * static_cast<float>(source_size));
    PrefilterSamples result;
    result.lowest_lod = std::log2(static_cast<float>(source_size));
    for (int i = 0; i < count; ++i) {
        // GGX half-vector sample around n (Karis 2013): φ = 2π ξ₁, cos θ = √((1 − ξ₂) / (1 + (α² − 1) ξ₂)).
        const float phi = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(count);
        const float xi = radicalInverse(static_cast<std::uint32_t>(i));
        const float cos_theta = std::sqrt((1.0f - xi) / (1.0f + (a2 - 1.0f) * xi));
        const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
        // l = 2 (v·h) h − v with v = n = z: n·h = v·h = cos θ and n·l = 2 cos²θ − 1.
        const float n_dot_l = 2.0f * cos_theta * cos_theta - 1.0f;
        if (n_dot_l <= 0.0f) continue;
        // The level whose texels cover the sample's solid angle 1 / (N · pdf), pdf = D (n·h) / (4 v·h) = D / 4
        // (Colbert and Křivánek's Ωs / Ωp, one level up for the filter's footprint).
        const float d = cos_theta * cos_theta * (a2 - 1.0f) + 1.0f;
        const float pdf = a2 / (kPi * d * d) / 4.0f + 1e-6f;
        const float sample_solid_angle = 1.0f / (static_cast<float>(count) * pdf);
        const float lod = alpha == 0.0f ? 0.0f : std::max(0.0f, 0.5f * std::log2(sample_solid_angle / texel_solid_angle) + 1.0f);
        const float s = 2.0f * cos_theta * sin_theta;
        result.samples.emplace_back(s * std::cos(phi), s * std::sin(phi), n_dot_l, lod);
        result.weight_sum += n_dot_l;
        result.lowest_lod = std::min(result.lowest_lod, lod);
    }
    return result;
}

void CubePasses::convert(const Environment& environment, RadianceCube& cube, Programs& programs) {
    gl::Texture source_cube, source_equirect;
    int source = 0;
    if (environment.kind == EnvironmentKind::Cubemap) {
        // Faces as stored (display values; the shader turns them into radiance), uploaded top
        // row first as t = 0, the orientation common skybox sets use.
        const int n = environment.faces[0].width;
        source_cube = makeCubeTexture(n, 1, GL_RGBA8);
        for (int face = 0; face < 6; ++face)
            source_cube.upload(face, n, n, GL_RGBA, GL_UNSIGNED_BYTE, environment.faces[face].rgba.data());
        source_cube.bind(gpu::kSourceUnit);
    } else {
        const HdrImage& e = environment.equirect;
        source_equirect = gl::Texture(GL_TEXTURE_2D);
        source_equirect.storage(1, GL_RGB32F, e.width, e.height);
        gl::checkAllocation("environment panorama (" + std::to_string(e.width) + "x" + std::to_string(e.height) + ")");
        source_equirect.upload(-1, e.width, e.height, GL_RGB, GL_FLOAT, e.rgb.data());
        source_equirect.setFilter(GL_LINEAR, GL_LINEAR);
        source_equirect.setWrap(GL_REPEAT, GL_CLAMP_TO_EDGE);
        source_equirect.bind(gpu::kSourceUnit + 1);
        source = 1;
    }
    if (!framebuffer_) framebuffer_ = gl::Framebuffer::create();
    const gl::Program& program = programs.get(ProgramId::CubeConvert);
    program.use();
    program.set("u_source", source);
    gl::apply(gl::presets::fullscreen({framebuffer_.id(), cube.size, cube.size}));
    for (int face = 0; face < 6; ++face) {
        framebuffer_.attach(GL_COLOR_ATTACHMENT0, cube.radiance, 0, face);
        gl::checkFramebufferComplete(framebuffer_.id(), "cube map face");
        program.set("u_face", face);
        gl::drawFullscreenTriangle(emptyVertexArray());
    }
}

void CubePasses::prefilter(RadianceCube& cube, Programs& programs, int samples, unsigned faces, unsigned levels,
                           std::optional<unsigned> changed) {
    // Kept until a chain is drawn: a mirror's probe asks for level 0 alone, for frames.
    cube.chain_stale |= changed.value_or(faces) & kAllCubeFaces;
    // The samples of each level to prefilter, and the lowest source level any of them reads.
    std::vector<PrefilterSamples> level_samples(static_cast<std::size_t>(std::max(cube.levels, 1)));
    float lowest_lod = std::log2(static_cast<float>(cube.size));
    for (int level = 1; level < cube.levels; ++level) {
        if (!(levels & (1u << level))) continue;
        const float roughness = static_cast<float>(level) / static_cast<float>(cube.levels - 1);
        // The first level is the largest and its lobe the narrowest: filtered importance
        // sampling needs fewer samples there.
        const int count = level == 1 ? std::max(samples / 2, 4) : samples;
        level_samples[static_cast<std::size_t>(level)] = prefilterSamples(roughness, count, cube.size);
        lowest_lod = std::min(lowest_lod, level_samples[static_cast<std::size_t>(level)].lowest_lod);
    }
    // Level 0 is the mirror-sharp one: a copy, of all six faces at once where all changed.
    if (levels & 1u) {
        if (faces == kAllCubeFaces)
            cube.radiance.copyFacesTo(cube.prefiltered, 0, 6, cube.size);
        else
            for (int face = 0; face < 6; ++face)
                if (faces & (1u << face)) cube.radiance.copyFacesTo(cube.prefiltered, face, 1, cube.size);
    }
    // A mirror's probe needs level 0 alone, and no chain.
    const unsigned filtered = levels & ((1u << cube.levels) - 1u) & ~1u;
    if (filtered == 0) return;
    rebuildRadianceChain(cube, programs, lowestLevelRead(lowest_lod));
    // The faces asked for: one layered draw a level (see cube_faces.geom), by a program with
    // the level's sample count compiled in.
    cube.radiance.bind(gpu::kSourceUnit);
    for (int level = 1; level < cube.levels; ++level) {
        if (!(levels & (1u << level))) continue;
        const PrefilterSamples& s = level_samples[static_cast<std::size_t>(level)];
        const int size = std::max(1, cube.size >> level);
        gl::apply(gl::presets::fullscreen({framebuffer_.id(), size, size}));
        const gl::Program& program = programs.prefilter(static_cast<int>(s.samples.size()));
        program.use();
        program.set("u_face_mask", static_cast<int>(faces));
        program.set("u_samples", std::span<const glm::vec4>(s.samples));
        program.set("u_weight_sum", s.weight_sum);
        framebuffer_.attach(GL_COLOR_ATTACHMENT0, cube.prefiltered, level);
        gl::checkFramebufferComplete(framebuffer_.id(), "cube map level");
        gl::drawFullscreenTriangle(emptyVertexArray());
    }
}

void CubePasses::rebuildRadianceChain(RadianceCube& cube, Programs& programs, int lowest_level) {
    if (!framebuffer_) framebuffer_ = gl::Framebuffer::create();
    const int last = fullChainLevels(cube.size) - 1;
    // Level `lowest_level` straight from level 0 (below level 2 that saves nothing), then each
    // level above it from the one below: glGenerateMipmap's 2×2 box filter, but one layered draw
    // a level (see cube_faces.geom) where llvmpipe blits each face of each level on its own.
    const int first = lowest_level < 2 ? 1 : lowest_level;
    // No tap crosses a face's edge, so a face's chain depends on its own level 0 alone: round
    // robin's one new face is all that changes. From another level all six are drawn: from a
    // lower one, the levels between were never drawn; from a higher one, the others' texels
    // would be the same means rounded otherwise.
    const unsigned faces = cube.chain_from == first ? cube.chain_stale : kAllCubeFaces;
    cube.chain_from = first;
    cube.chain_stale = 0;
    if (faces == 0) return;
    cube.radiance_faces.bind(gpu::kSourceUnit);
    for (int level = first; level <= last; ++level) {
        const int source = level == first ? 0 : level - 1;
        // Sampling reads the source level only while `level` is drawn.
        cube.radiance_faces.setLevelRange(source, source);
        const gl::Program& program = programs.cubeDownsample(1 << (level - source));
        program.use();
        program.set("u_face_mask", static_cast<int>(faces));
        program.set("u_source_size", static_cast<float>(cube.size >> source));
        gl::apply(gl::presets::fullscreen({framebuffer_.id(), cube.size >> level, cube.size >> level}));
        framebuffer_.attach(GL_COLOR_ATTACHMENT0, cube.radiance, level);
        gl::checkFramebufferComplete(framebuffer_.id(), "cube map level");
        gl::drawFullscreenTriangle(emptyVertexArray());
    }
}

std::array<Image, 6> CubePasses::readFaces(const gl::Texture& cube, int size) const {
    std::array<Image, 6> faces;
    std::vector<float> rgba(std::size_t(size) * size * 4);
    for (int face = 0; face < 6; ++face) {
        cube.readFace(face, size, rgba.data(), rgba.size() * sizeof(float));
        Image& img = faces[face];
        img.width = img.height = size;
        img.rgba.resize(std::size_t(size) * size * 4);
        for (std::size_t p = 0; p < std::size_t(size) * size; ++p) {
            const glm::u8vec3 d = toDisplayBytes(glm::vec3(rgba[p * 4], rgba[p * 4 + 1], rgba[p * 4 + 2]));
            for (int c = 0; c < 3; ++c) img.rgba[p * 4 + c] = d[c];
            img.rgba[p * 4 + 3] = 255;
        }
    }
    return faces;
}

}  // namespace speculum
