// GGX prefiltering of a radiance cube map for one roughness (one mip level, one face): the
// split-sum's first term (Karis, "Real Shading in Unreal Engine 4", 2013), importance-sampled,
// each sample read from the source's mip chain at the level its solid angle covers (filtered
// importance sampling: Colbert and Křivánek, GPU Gems 3, ch. 20) so that few samples suffice.
in vec2 v_clip;
uniform int u_face;
uniform float u_roughness;
uniform int u_sample_count;
uniform float u_source_size;  // face size of the source's level 0
layout(binding = 3) uniform samplerCube u_source;
layout(location = 0) out vec4 o_radiance;

const float kPi = 3.14159265358979;

vec2 hammersley(uint i, uint n) {
    uint bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2(float(i) / float(n), float(bits) * 2.3283064365386963e-10);
}

void main() {
    vec3 n = normalize(cubeFaceDirection(u_face, v_clip * 0.5 + 0.5));
    vec3 v = n;  // the split-sum's assumption: view along the normal
    float alpha = u_roughness * u_roughness;
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 tangent = normalize(cross(up, n));
    vec3 bitangent = cross(n, tangent);
    float texel_solid_angle = 4.0 * kPi / (6.0 * u_source_size * u_source_size);

    vec3 sum = vec3(0.0);
    float weight = 0.0;
    uint count = uint(u_sample_count);
    for (uint i = 0u; i < count; ++i) {
        vec2 xi = hammersley(i, count);
        // GGX half-vector sample around n.
        float phi = 2.0 * kPi * xi.x;
        float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
        float sin_theta = sqrt(1.0 - cos_theta * cos_theta);
        vec3 h = tangent * (cos(phi) * sin_theta) + bitangent * (sin(phi) * sin_theta) + n * cos_theta;
        // With v = n and the frame orthonormal, n·h = v·h = cos θ and n·l = 2 cos²θ − 1: the same
        // for every texel, so the branch, the weight and the level below are visibly uniform
        // (llvmpipe's instruction count is the same either way: 1069.6 M against 1070.5 M a
        // frame for scenes/probe_bench.json's 256² probe).
        float n_dot_h = cos_theta;
        float n_dot_l = 2.0 * cos_theta * cos_theta - 1.0;
        if (n_dot_l <= 0.0) continue;
        vec3 l = normalize(2.0 * n_dot_h * h - v);
        float a2 = alpha * alpha;
        float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
        float pdf = a2 / (kPi * d * d) / 4.0 + 1e-6;  // D·(n·h)/(4·(v·h)) with v = n
        float sample_solid_angle = 1.0 / (float(count) * pdf);
        float lod = alpha == 0.0 ? 0.0 : 0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0;
        sum += textureLod(u_source, l, max(lod, 0.0)).rgb * n_dot_l;
        weight += n_dot_l;
    }
    o_radiance = vec4(sum / max(weight, 1e-6), 1.0);
}
