// Environment lookups for the reference tracer (see environment.hpp).
#include "trace/environment.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/display.hpp"
#include "trace/sampling.hpp"

namespace speculum::trace {

EnvironmentLookup::EnvironmentLookup(const Environment& environment) : env_(environment) {
    uniform_ = fromDisplay(environment.color);
}

int cubeFace(glm::vec3 d, glm::vec2& st) {
    const glm::vec3 a = glm::abs(d);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0f ? 0 : 1;
        sc = d.x >= 0.0f ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0f ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0.0f ? d.z : -d.z;
        ma = a.y;
    } else {
        face = d.z >= 0.0f ? 4 : 5;
        sc = d.z >= 0.0f ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    st = {0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)};
    return face;
}

const float* srgbDecodeTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[std::size_t(i)] = srgbDecode(float(i) / 255.0f);
        return t;
    }();
    return table.data();
}

namespace {

// Coordinates made safe to convert to texel indices: non-finite ones to 0, repeated ones into
// [0, 1) and mirrored ones into [0, 2) (a uv of 1e10 must not overflow an int; whole periods
// change no lookup), clamped ones to just around the edge.
float wrapCoordinate(float x, TextureWrap wrap) {
    if (!std::isfinite(x)) return 0.0f;
    switch (wrap) {
        case TextureWrap::Repeat: return x - std::floor(x);
        case TextureWrap::MirroredRepeat: return x - 2.0f * std::floor(0.5f * x);
        case TextureWrap::ClampToEdge: break;
    }
    return std::clamp(x, -1.0f, 2.0f);
}
float wrapCoordinate(float x, bool repeat) {
    return wrapCoordinate(x, repeat ? TextureWrap::Repeat : TextureWrap::ClampToEdge);
}

// The OpenGL 4.5 core specification's wrap of a texel index i into 0..n−1 (§8.14.2, table 8.20):
// mirrored repeat is (n − 1) − mirror((i mod 2n) − n), mirror(a) = a ≥ 0 ? a : −(1 + a).
int wrapIndex(int i, int n, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge: return std::clamp(i, 0, n - 1);
        case TextureWrap::MirroredRepeat: {
            int m = i % (2 * n);
            if (m < 0) m += 2 * n;
            return m < n ? m : 2 * n - 1 - m;
        }
        case TextureWrap::Repeat: break;
    }
    const int m = i % n;
    return m < 0 ? m + n : m;
}

// The texels one axis of a lookup reads and the second one's weight: NEAREST the texel under
// the coordinate (i = ⌊u·n⌋), LINEAR the two around it (§8.14.2: i0 = ⌊u·n − ½⌋).
struct Taps {
    int i0, i1;
    float weight;
};
Taps taps(float x, int n, TextureWrap wrap, TextureFilter filter) {
    const float u = wrapCoordinate(x, wrap) * float(n);
    if (filter == TextureFilter::Nearest) {
        const int i = wrapIndex(int(std::floor(u)), n, wrap);
        return {i, i, 0.0f};
    }
    const float f = std::floor(u - 0.5f);
    return {wrapIndex(int(f), n, wrap), wrapIndex(int(f) + 1, n, wrap), u - 0.5f - f};
}

// The sampler's lookup of `texel(x, y)` at level 0, by its magnification filter.
template <typename Texel>
auto lookup(const Image& image, glm::vec2 uv, const TextureSampler& sampler, Texel texel) {
    const Taps x = taps(uv.x, image.width, sampler.wrap_s, sampler.mag_filter);
    const Taps y = taps(uv.y, image.height, sampler.wrap_t, sampler.mag_filter);
    const auto top = texel(x.i0, y.i0) + (texel(x.i1, y.i0) - texel(x.i0, y.i0)) * x.weight;
    const auto bottom = texel(x.i0, y.i1) + (texel(x.i1, y.i1) - texel(x.i0, y.i1)) * x.weight;
    return top + (bottom - top) * y.weight;
}

TextureSampler bilinear(bool repeat) {
    TextureSampler s;
    s.wrap_s = s.wrap_t = repeat ? TextureWrap::Repeat : TextureWrap::ClampToEdge;
    return s;
}

}  // namespace

glm::vec3 textureRgb8(const Image& image, glm::vec2 uv, const TextureSampler& sampler, const float* decode) {
    return lookup(image, uv, sampler, [&](int tx, int ty) {
        const std::uint8_t* p = &image.rgba[(std::size_t(ty) * std::size_t(image.width) + std::size_t(tx)) * 4];
        if (decode) return glm::vec3(decode[p[0]], decode[p[1]], decode[p[2]]);
        return glm::vec3(p[0], p[1], p[2]) * (1.0f / 255.0f);
    });
}

float textureAlpha8(const Image& image, glm::vec2 uv, const TextureSampler& sampler) {
    return lookup(image, uv, sampler, [&](int tx, int ty) {
        return float(image.rgba[(std::size_t(ty) * std::size_t(image.width) + std::size_t(tx)) * 4 + 3]) * (1.0f / 255.0f);
    });
}

glm::vec3 bilinearRgb8(const Image& image, glm::vec2 uv, bool repeat, const float* decode) {
    return textureRgb8(image, uv, bilinear(repeat), decode);
}

float bilinearAlpha8(const Image& image, glm::vec2 uv) { return textureAlpha8(image, uv, bilinear(true)); }

namespace {

// GL_LINEAR on the RGB32F panorama: repeat in u, clamp to edge in v (cube_maps.cpp).
glm::vec3 bilinearHdr(const HdrImage& image, glm::vec2 uv) {
    const int w = image.width, h = image.height;
    uv = {wrapCoordinate(uv.x, /*repeat=*/true), wrapCoordinate(uv.y, /*repeat=*/false)};
    const float x = uv.x * float(w) - 0.5f, y = uv.y * float(h) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    const auto wrap_u = [w](int i) {
        i %= w;
        return i < 0 ? i + w : i;
    };
    const int x0 = wrap_u(int(fx)), x1 = wrap_u(int(fx) + 1);
    const int y0 = std::clamp(int(fy), 0, h - 1), y1 = std::clamp(int(fy) + 1, 0, h - 1);
    const auto texel = [&](int tx, int ty) {
        const float* p = &image.rgb[(std::size_t(ty) * std::size_t(w) + std::size_t(tx)) * 3];
        return glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(texel(x0, y0), texel(x1, y0), ax), glm::mix(texel(x0, y1), texel(x1, y1), ax), ay);
}

}  // namespace

glm::vec3 EnvironmentLookup::radiance(glm::vec3 d) const {
    switch (env_.kind) {
        case EnvironmentKind::Color: return uniform_;
        case EnvironmentKind::Cubemap: {
            // The faces are display-referred: filtered as stored, then turned into radiance.
            glm::vec2 st;
            const int face = cubeFace(d, st);
            return fromDisplay(bilinearRgb8(env_.faces[std::size_t(face)], st, /*repeat=*/false));
        }
        case EnvironmentKind::Equirect: {
            // Row 0 is straight up (+y); the centre column looks along −z, longitude towards +x.
            d = glm::normalize(d);
            const glm::vec2 uv{0.5f + std::atan2(d.x, -d.z) / (2.0f * kPi), std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
            return bilinearHdr(env_.equirect, uv);
        }
    }
    return uniform_;
}

glm::vec3 EnvironmentLookup::diffuse(glm::vec3 n, SampleRng& rng) const {
    if (env_.kind == EnvironmentKind::Color) return uniform_;
    return radiance(sampleCosine(n, rng.next2()));
}

}  // namespace speculum::trace
