// GGX prefiltering of a radiance cube map for one roughness (one mip level): the
// split-sum's first term (Karis, "Real Shading in Unreal Engine 4", 2013), importance-sampled,
// each sample read from the source's mip chain at the level its solid angle covers (filtered
// importance sampling: Colbert and Křivánek, GPU Gems 3, ch. 20) so that few samples suffice.
//
// With the split sum's v = n, a sample's light direction in the normal's frame, its weight n·l
// and its level are the same for every texel; CubePasses::prefilter computes them once
// (prefilterSamples in render/cube_maps.cpp) and each texel only turns them into its frame.
// The faces of a level are one draw (cube_faces.geom), which gives each its face.
in vec2 g_clip;
flat in int g_face;
uniform int u_sample_count;
uniform vec4 u_samples[kMaxPrefilterSamples];  // xyz: l in the frame (tangent, bitangent, n),
                                               // so z = n·l, the weight; w: the source level
uniform float u_weight_sum;                    // Σ n·l
layout(binding = 3) uniform samplerCube u_source;
layout(location = 0) out vec4 o_radiance;

void main() {
    vec3 n = normalize(cubeFaceDirection(g_face, g_clip * 0.5 + 0.5));
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 tangent = normalize(cross(up, n));
    vec3 bitangent = cross(n, tangent);

    vec3 sum = vec3(0.0);
    for (int i = 0; i < u_sample_count; ++i) {
        vec4 s = u_samples[i];
        vec3 l = tangent * s.x + bitangent * s.y + n * s.z;
        sum += textureLod(u_source, l, s.w).rgb * s.z;
    }
    o_radiance = vec4(sum / u_weight_sum, 1.0);
}
