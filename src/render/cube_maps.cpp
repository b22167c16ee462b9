// Cube map creation, conversion, GGX prefiltering and read-back.
#include "render/cube_maps.hpp"

#include <algorithm>
#include <cmath>

#include "gl/debug.hpp"
#include "gl/framebuffer.hpp"
#include "gl/state.hpp"
#include "render/display.hpp"
#include "shaders/common.glsl"
#include "speculum/error.hpp"

namespace speculum {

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
    const int full_chain = 1 + static_cast<int>(std::floor(std::log2(size)));
    cube.radiance = makeCubeTexture(size, full_chain, GL_RGBA16F);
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



}  // namespace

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

void CubePasses::prefilter(RadianceCube& cube, Programs& programs, int samples, unsigned faces, unsigned levels) {
    cube.radiance.generateMipmaps();
    // Level 0 is the mirror-sharp one: a copy.
    for (int face = 0; face < 6; ++face)
        if (faces & (1u << face) && levels & 1u)
            cube.radiance.copyFaceTo(cube.prefiltered, face, cube.size);
    if (cube.levels < 2) return;
    if (!framebuffer_) framebuffer_ = gl::Framebuffer::create();
    const gl::Program& program = programs.get(ProgramId::Prefilter);
    program.use();
    program.set("u_source_size", static_cast<float>(cube.size));
    cube.radiance.bind(gpu::kSourceUnit);
    for (int level = 1; level < cube.levels; ++level) {
        if (!(levels & (1u << level))) continue;
        const int size = std::max(1, cube.size >> level);
        gl::apply(gl::presets::fullscreen({framebuffer_.id(), size, size}));
        program.set("u_roughness", static_cast<float>(level) / static_cast<float>(cube.levels - 1));
        // The first level is the largest and its lobe the narrowest: filtered importance
        // sampling needs fewer samples there.
        program.set("u_sample_count", level == 1 ? std::max(samples / 2, 4) : samples);
        for (int face = 0; face < 6; ++face) {
            if (!(faces & (1u << face))) continue;
            framebuffer_.attach(GL_COLOR_ATTACHMENT0, cube.prefiltered, level, face);
            gl::checkFramebufferComplete(framebuffer_.id(), "cube map face");
            program.set("u_face", face);
            gl::drawFullscreenTriangle(emptyVertexArray());
        }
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
