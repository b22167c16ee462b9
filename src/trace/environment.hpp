// The environment as the reference sees it: radiance along a world direction, from the six LDR
// cube faces or the HDR panorama at full resolution (bilinear, level 0), or the uniform colour.
// The same conversions as src/shaders/cube_convert.frag and src/render/cube_maps.cpp.
#pragma once

#include <glm/glm.hpp>

#include "speculum/scene.hpp"
#include "trace/sampling.hpp"

namespace speculum::trace {

class EnvironmentLookup {
public:
    explicit EnvironmentLookup(const Environment& environment);
    glm::vec3 radiance(glm::vec3 direction) const;
    // E_env(n) = (1/π) ∫ L_env(l) max(n·l, 0) dl, the cosine-weighted mean of the environment
    // about unit n (what a white Lambertian surface reflects), estimated without bias: exactly
    // the colour for a uniform environment, otherwise one cosine-sampled lookup (pdf cos/π
    // cancels) in a direction drawn from `rng` (which a uniform one leaves untouched). No rays:
    // the environment alone, as the rasterizer's irradiance map.
    glm::vec3 diffuse(glm::vec3 n, SampleRng& rng) const;
    // Only Color environments: the radiance that displays as environment.color.
    glm::vec3 uniformRadiance() const { return uniform_; }

private:
    const Environment& env_;
    glm::vec3 uniform_{0.0f};
};

// Where a direction meets the cube, by the OpenGL specification's face selection table
// (4.5 core, table 8.19): face index (+X −X +Y −Y +Z −Z) and (s, t) in [0,1]², t = 0 being the
// first row uploaded (row 0 of the face image).
int cubeFace(glm::vec3 d, glm::vec2& st);

// Bilinear at level 0 of an RGBA8 image's RGB as floats in [0, 1] (GL_LINEAR, unnormalised
// texel centres at i + ½); `repeat` wraps both axes, otherwise clamps to the edge texels.
glm::vec3 bilinearRgb8(const Image& image, glm::vec2 uv, bool repeat, const float* decode = nullptr);

// The same bilinear lookup, repeated, of the alpha channel (linear: GL_SRGB8_ALPHA8's alpha is).
float bilinearAlpha8(const Image& image, glm::vec2 uv);

// mesh.frag textureUv(): the coordinate set a texture reads (uv or uv1, each times the
// material's uv_scale) through its KHR_texture_transform.
inline glm::vec2 textureUv(glm::vec2 uv, glm::vec2 uv1, const TextureTransform& t) {
    const glm::vec2 c = t.tex_coord == 1 ? uv1 : uv;
    if (t.rotation == 0.0f) return c * t.scale + t.offset;  // the same, without the trigonometry
    return glm::vec2(t.matrix() * glm::vec3(c, 1.0f));
}

// A texture's lookup through its sampler (glTF 2.0 §3.8.4): wrap modes per axis as GL applies
// them, at level 0 with the magnification filter. The tracer has no pixel footprint to pick a
// mipmap level by; its samples per pixel average what minification filters away.
glm::vec3 textureRgb8(const Image& image, glm::vec2 uv, const TextureSampler& sampler, const float* decode = nullptr);
float textureAlpha8(const Image& image, glm::vec2 uv, const TextureSampler& sampler);

// The sRGB transfer function's inverse as a table of the 256 byte values (GL_SRGB8_ALPHA8).
const float* srgbDecodeTable();

}  // namespace speculum::trace
