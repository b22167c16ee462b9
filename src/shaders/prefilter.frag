// GGX prefiltering of a radiance cube map for one roughness (one mip level): the
// split-sum's first term (Karis, "Real Shading in Unreal Engine 4", 2013), importance-sampled,
// each sample read from the source's mip chain at the level its solid angle covers (filtered
// importance sampling: Colbert and Křivánek, GPU Gems 3, ch. 20) so that few samples suffice.
//
// With the split sum's v = n, a sample's light direction in the normal's frame, its weight n·l
// and its level are the same for every texel; CubePasses::prefilter computes them once
// (prefilterSamples in render/cube_maps.cpp) and each texel only turns them into its frame.
// The faces of a level are one draw (cube_faces.geom), which gives each its face.
//
// SAMPLE_COUNT (1 ... kMaxPrefilterSamples) is compiled in (Programs::prefilter): with a
// constant trip count Mesa unrolls the loop, so each sample's uniform is read at a constant
// index and its level is the same for every pixel. With a 256² probe every frame that took
// probe_bench's frame from 1,614 M to 1,590 M instructions on llvmpipe (callgrind), about 8 % of
// the level-1 draw, against a uniform count; the sums, and the images, are the same.
// Variants: SAMPLE_COUNT=1 | SAMPLE_COUNT=8 | SAMPLE_COUNT=16 | SAMPLE_COUNT=64
#ifndef SAMPLE_COUNT
#error SAMPLE_COUNT must be defined (1 ... kMaxPrefilterSamples)
#endif
in vec2 g_clip;
flat in int g_face;
uniform vec4 u_samples[SAMPLE_COUNT];  // xyz: l in the frame (tangent, bitangent, n), so
                                       // z = n·l, the weight; w: the source level
uniform float u_weight_sum;            // Σ n·l
layout(binding = 3) uniform samplerCube u_source;
layout(location = 0) out vec4 o_radiance;

void main() {
    vec3 n = normalize(cubeFaceDirection(g_face, g_clip * 0.5 + 0.5));
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 tangent = normalize(cross(up, n));
    vec3 bitangent = cross(n, tangent);

    vec3 sum = vec3(0.0);
    for (int i = 0; i < SAMPLE_COUNT; ++i) {
        vec4 s = u_samples[i];
        vec3 l = tangent * s.x + bitangent * s.y + n * s.z;
        sum += textureLod(u_source, l, s.w).rgb * s.z;
    }
    o_radiance = vec4(sum / u_weight_sum, 1.0);
}
