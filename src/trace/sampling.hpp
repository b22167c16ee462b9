// Random numbers and sample placement for the reference tracer. Every number is a pure function
// of (seed, pixel, sample, dimension): a counter-based hash, so that an image does not depend on
// the number of threads or the order in which tiles run. No state is shared between pixels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

// Internal to libspeculum: hidden, so that the library calls these helpers directly (no PLT,
// no interposition) and may inline them.
#pragma GCC visibility push(hidden)
namespace speculum::trace {

inline constexpr float kPi = 3.14159265358979f;

// splitmix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mix, good avalanche.
inline std::uint64_t mix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

// A 24-bit float in [0, 1) from the hash of its four coordinates.
inline float hashUniform(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample, std::uint64_t dimension) {
    std::uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ull);
    h = mix64(h ^ pixel);
    h = mix64(h ^ (sample << 20) ^ dimension);
    return float(h >> 40) * (1.0f / 16777216.0f);
}

// Kensler's hash-based permutation of 0..n−1 selected by `pattern` (Kensler 2013, "Correlated
// Multi-Jittered Sampling", listing 3): a bijection computed without storing it.
inline std::uint32_t permute(std::uint32_t i, std::uint32_t n, std::uint32_t pattern) {
    std::uint32_t w = n - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {  // cycle-walking: the mix is a bijection of 0..w, repeated until it lands below n
        i ^= pattern;
        i *= 0xe170893du;
        i ^= pattern >> 16;
        i ^= (i & w) >> 4;
        i ^= pattern >> 8;
        i *= 0x0929eb3fu;
        i ^= pattern >> 23;
        i ^= (i & w) >> 1;
        i *= 1u | pattern >> 27;
        i *= 0x6935fa69u;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & w) >> 2;
        i *= 0xc860a3dfu;
        i &= w;
        i ^= i >> 5;
    } while (i >= n);
    return (i + pattern) % n;
}

// Kensler's hashed float in [0, 1) (listing 4).
inline float patternFloat(std::uint32_t i, std::uint32_t pattern) {
    i ^= pattern;
    i ^= i >> 17;
    i ^= i >> 10;
    i *= 0xb36534e5u;
    i ^= i >> 12;
    i ^= i >> 21;
    i *= 0x93fc4795u;
    i ^= 0xdf6e307fu;
    i ^= i >> 17;
    i *= 1u | pattern >> 18;
    return std::min(float(i) * (1.0f / 4294967808.0f), 0x1.fffffep-1f);
}

// Sample s of n in [0,1)²: correlated multi-jittered (Kensler 2013, listing 5, any n): an
// m × ⌈n/m⌉ jittered grid (m = ⌊√n⌋) whose points are also stratified in x and y alone, shuffled
// by `pattern`. A square n gives the jittered √n × √n grid with n-rooks strata on top.
// The grid of n samples, computed once per pixel rather than once per point.
struct MultiJitterGrid {
    std::uint32_t n, m, rows;  // m = ⌊√n⌋ columns, ⌈n/m⌉ rows
    float inverse_m, inverse_rows;
    explicit MultiJitterGrid(std::uint32_t n_)
        : n(n_), m(std::max(1u, std::uint32_t(std::sqrt(double(n_))))), rows((n_ + m - 1) / m),
          inverse_m(1.0f / float(m)), inverse_rows(1.0f / float(rows)) {}
};

inline glm::vec2 multiJittered(std::uint32_t s, const MultiJitterGrid& g, std::uint32_t pattern) {
    s = permute(s, g.n, pattern * 0x51633e2du);
    const std::uint32_t column = s % g.m, row = s / g.m;
    const std::uint32_t sx = permute(column, g.m, pattern * 0x68bc21ebu);
    const std::uint32_t sy = permute(row, g.rows, pattern * 0x02e5be93u);
    const float jx = patternFloat(s, pattern * 0x967a889bu), jy = patternFloat(s, pattern * 0x368cc8b7u);
    return {std::min((float(column) + (float(sy) + jx) * g.inverse_rows) * g.inverse_m, 0x1.fffffep-1f),
            std::min((float(row) + (float(sx) + jy) * g.inverse_m) * g.inverse_rows, 0x1.fffffep-1f)};
}

// The parts of a pixel's numbers that do not depend on the sample, hashed once per pixel
// instead of once per number: hashUniform's first two rounds and the stratified pairs' shuffles.
struct PixelStream {
    static constexpr std::uint32_t kStratifiedPairs = 3;
    std::uint64_t key = 0;  // mix64(mix64(seed ^ φ) ^ pixel)
    std::uint32_t patterns[kStratifiedPairs] = {};
    MultiJitterGrid grid;  // of the pixel's samples

    PixelStream(std::uint64_t seed, std::uint64_t pixel, std::uint32_t samples)
        : key(mix64(mix64(seed ^ 0x9e3779b97f4a7c15ull) ^ pixel)), grid(samples) {
        for (std::uint32_t pair = 0; pair < kStratifiedPairs; ++pair)
            patterns[pair] = std::uint32_t(mix64(seed ^ mix64(pixel ^ (std::uint64_t(pair) << 48))));
    }
};

// One camera sample's stream of numbers: each call takes the next dimension. The first
// kStratifiedPairs 2D draws (the pixel position, then the first bounces' directions) are points
// of a per-pixel multi-jittered set over the pixel's samples, each pair with its own shuffle so
// that the dimensions stay independent; later draws are plain hashed numbers. The numbers are
// hashUniform(seed, pixel, sample, dimension) exactly, one mix per number.
struct SampleRng {
    const PixelStream* pixel = nullptr;  // its sample count is the size of the stratified sets
    std::uint64_t sample = 0;
    std::uint32_t dimension = 0, pair = 0;

    float next() {
        const std::uint64_t h = mix64(pixel->key ^ (sample << 20) ^ dimension++);
        return float(h >> 40) * (1.0f / 16777216.0f);
    }
    glm::vec2 next2() {
        if (pair < PixelStream::kStratifiedPairs)
            return multiJittered(std::uint32_t(sample), pixel->grid, pixel->patterns[pair++]);
        const float a = next();
        return {a, next()};
    }
};

// An orthonormal basis around unit n (Duff et al. 2017, "Building an orthonormal basis, revisited").
inline void basisAround(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

inline glm::vec3 toWorld(glm::vec3 local, glm::vec3 n) {
    glm::vec3 t, b;
    basisAround(n, t, b);
    return local.x * t + local.y * b + local.z * n;
}

// Cosine-weighted hemisphere about n (Malley's method): pdf = cos θ / π.
inline glm::vec3 sampleCosine(glm::vec3 n, glm::vec2 u) {
    const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
    const glm::vec3 local{r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x))};
    return glm::normalize(toWorld(local, n));
}

// A GGX normal visible from v, about n, isotropic α = roughness²: pdf(h) = G1(v) max(v·h, 0)
// D(h) / (n·v) (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4)).
// Unlike sampling D(h)(n·h), the weight of the reflected direction stays bounded at grazing
// views. Drawn as Dupuy and Benyoub 2023 ("Sampling Visible GGX Normals with Spherical Caps",
// CGF 42(8), listing 3): in the hemisphere configuration the visible normals are v plus a
// uniform point of the unit sphere's cap z > −v.z; the same distribution as Heitz's listing 1
// without its frame about v. v below the surface (a shading normal turned from the eye) is
// lifted to just above it.
inline glm::vec3 sampleGgxVisibleNormal(glm::vec3 n, glm::vec3 v, float alpha, glm::vec2 u) {
    glm::vec3 t, b;
    basisAround(n, t, b);
    const glm::vec3 v_local{glm::dot(v, t), glm::dot(v, b), std::max(glm::dot(v, n), 1e-4f)};
    // The view in the hemisphere configuration, where the distribution is the unit sphere's.
    const glm::vec3 vh = glm::normalize(glm::vec3(alpha * v_local.x, alpha * v_local.y, v_local.z));
    const float phi = 2.0f * kPi * u.x;
    const float z = (1.0f - u.y) * (1.0f + vh.z) - vh.z;  // uniform in (−vh.z, 1]
    const float sin_theta = std::sqrt(std::clamp(1.0f - z * z, 0.0f, 1.0f));
    const glm::vec3 nh{sin_theta * std::cos(phi) + vh.x, sin_theta * std::sin(phi) + vh.y, z + vh.z};  // unnormalised
    // Back to the ellipsoid configuration.
    const glm::vec3 h_local = glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(0.0f, nh.z)));
    return h_local.x * t + h_local.y * b + h_local.z * n;  // (t, b, n) orthonormal: already unit
}

// The exact Smith masking of GGX, G1(v) = 2 (n·v) / (n·v + sqrt(α² + (1 − α²)(n·v)²)) (Heitz
// 2014, eq. 72 rewritten): the normalisation of the visible-normal distribution.
inline float smithG1Ggx(float n_dot_v, float alpha) {
    const float a2 = alpha * alpha;
    return 2.0f * n_dot_v / (n_dot_v + std::sqrt(a2 + (1.0f - a2) * n_dot_v * n_dot_v));
}

}  // namespace speculum::trace
#pragma GCC visibility pop
