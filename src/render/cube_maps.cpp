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
    glTextureStorage2D(tex.id(), levels, internal_format, size, size);
    gl::checkAllocation("cube map (" + std::to_string(size) + " pixels a face, " + std::to_string(levels) + " levels)");
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(tex.id(), wrap, GL_CLAMP_TO_EDGE);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAX_LEVEL, levels - 1);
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
    const float zero[4] = {0, 0, 0, 0};
    for (int level = 0; level < cube.levels; ++level)
        glClearTexImage(cube.prefiltered.id(), level, GL_RGBA, GL_FLOAT, zero);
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

void CubePasses::bindEmptyVertexArray() {
    if (!empty_) empty_ = gl::VertexArray::create();
    glBindVertexArray(empty_.id());
}

namespace {

// Full-screen triangles into cube faces: no depth, no culling, no stencil, no blending.
void fullscreenState() {
    gl::PipelineState s;
    s.depth_test = false;
    s.depth_write = false;
    s.cull_back_faces = false;
    gl::apply(s);
}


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
            glTextureSubImage3D(source_cube.id(), 0, 0, 0, face, n, n, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                                environment.faces[face].rgba.data());
        glBindTextureUnit(gpu::kSourceUnit, source_cube.id());
    } else {
        const HdrImage& e = environment.equirect;
        source_equirect = gl::Texture(GL_TEXTURE_2D);
        glTextureStorage2D(source_equirect.id(), 1, GL_RGB32F, e.width, e.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(source_equirect.id(), 0, 0, 0, e.width, e.height, GL_RGB, GL_FLOAT, e.rgb.data());
        glTextureParameteri(source_equirect.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(source_equirect.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(source_equirect.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTextureParameteri(source_equirect.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTextureUnit(gpu::kSourceUnit + 1, source_equirect.id());
        source = 1;
    }
    if (!framebuffer_) framebuffer_ = gl::Framebuffer::create();
    const gl::Program& program = programs.get(ProgramId::CubeConvert);
    program.use();
    program.set("u_source", source);
    fullscreenState();
    bindEmptyVertexArray();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, cube.size, cube.size);
    for (int face = 0; face < 6; ++face) {
        glNamedFramebufferTextureLayer(framebuffer_.id(), GL_COLOR_ATTACHMENT0, cube.radiance.id(), 0, face);
        gl::checkFramebufferComplete(framebuffer_.id(), "cube map face");
        program.set("u_face", face);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}

void CubePasses::prefilter(RadianceCube& cube, Programs& programs, int samples, unsigned faces, unsigned levels) {
    glGenerateTextureMipmap(cube.radiance.id());
    // Level 0 is the mirror-sharp one: a copy.
    for (int face = 0; face < 6; ++face)
        if (faces & (1u << face) && levels & 1u)
            glCopyImageSubData(cube.radiance.id(), GL_TEXTURE_CUBE_MAP, 0, 0, 0, face, cube.prefiltered.id(),
                               GL_TEXTURE_CUBE_MAP, 0, 0, 0, face, cube.size, cube.size, 1);
    if (cube.levels < 2) return;
    if (!framebuffer_) framebuffer_ = gl::Framebuffer::create();
    const gl::Program& program = programs.get(ProgramId::Prefilter);
    program.use();
    program.set("u_source_size", static_cast<float>(cube.size));
    glBindTextureUnit(gpu::kSourceUnit, cube.radiance.id());
    fullscreenState();
    bindEmptyVertexArray();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    for (int level = 1; level < cube.levels; ++level) {
        if (!(levels & (1u << level))) continue;
        const int size = std::max(1, cube.size >> level);
        glViewport(0, 0, size, size);
        program.set("u_roughness", static_cast<float>(level) / static_cast<float>(cube.levels - 1));
        // The first level is the largest and its lobe the narrowest: filtered importance
        // sampling needs fewer samples there.
        program.set("u_sample_count", level == 1 ? std::max(samples / 2, 4) : samples);
        for (int face = 0; face < 6; ++face) {
            if (!(faces & (1u << face))) continue;
            glNamedFramebufferTextureLayer(framebuffer_.id(), GL_COLOR_ATTACHMENT0, cube.prefiltered.id(), level, face);
            gl::checkFramebufferComplete(framebuffer_.id(), "cube map face");
            program.set("u_face", face);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
}

std::array<Image, 6> CubePasses::readFaces(const gl::Texture& cube, int size) const {
    std::array<Image, 6> faces;
    std::vector<float> rgba(std::size_t(size) * size * 4);
    for (int face = 0; face < 6; ++face) {
        glGetTextureSubImage(cube.id(), 0, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT,
                             static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
        Image& img = faces[face];
        img.width = img.height = size;
        img.rgba.resize(std::size_t(size) * size * 4);
        for (std::size_t p = 0; p < std::size_t(size) * size; ++p) {
            const glm::vec3 d = toDisplay(glm::vec3(rgba[p * 4], rgba[p * 4 + 1], rgba[p * 4 + 2]));
            for (int c = 0; c < 3; ++c)
                img.rgba[p * 4 + c] = static_cast<std::uint8_t>(std::lround(std::clamp(d[c], 0.0f, 1.0f) * 255.0f));
            img.rgba[p * 4 + 3] = 255;
        }
    }
    return faces;
}

}  // namespace speculum
