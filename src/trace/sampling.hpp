// Random numbers and sample placement for the reference tracer. Every number is a pure function
// of (seed, pixel, sample, dimension): a counter-based hash, so that an image does not depend on
// the number of threads or the order in which tiles run. No state is shared between pixels.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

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

// One camera sample's stream of numbers: each call takes the next dimension.
struct SampleRng {
    std::uint64_t seed = 0, pixel = 0, sample = 0;
    std::uint32_t dimension = 0;
    float next() { return hashUniform(seed, pixel, sample, dimension++); }
    glm::vec2 next2() {
        const float a = next();
        return {a, next()};
    }
};

// The offset in [0,1)² of sample i of n within its pixel. n a square: a jittered √n × √n grid
// (stratified sampling). Otherwise Roberts' R2 sequence (the plastic number's generalised golden
// ratio), Cranley-Patterson rotated by a per-pixel random shift so that neighbours differ.
inline glm::vec2 pixelOffset(int i, int n, glm::vec2 jitter, glm::vec2 rotation) {
    const int side = int(std::lround(std::sqrt(double(n))));
    if (side * side == n) return {(float(i % side) + jitter.x) / float(side), (float(i / side) + jitter.y) / float(side)};
    constexpr double g = 1.32471795724474602596;  // x³ = x + 1
    const double r2x = std::fmod(0.5 + double(i) / g + rotation.x, 1.0);
    const double r2y = std::fmod(0.5 + double(i) / (g * g) + rotation.y, 1.0);
    return {float(r2x), float(r2y)};
}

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

// A GGX half vector about n, distributed as D(h)·(n·h) (Walter et al. 2007, eq. 35-36 with
// alpha = roughness², Karis 2013): cos²θ = (1 − u) / (1 + (α² − 1) u).
inline glm::vec3 sampleGgxHalfVector(glm::vec3 n, float alpha, glm::vec2 u) {
    const float a2 = alpha * alpha;
    const float cos2 = (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x);
    const float cos_theta = std::sqrt(std::max(0.0f, cos2)), sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos2));
    const float phi = 2.0f * kPi * u.y;
    return glm::normalize(toWorld({sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta}, n));
}

}  // namespace speculum::trace
