// Level L of a radiance cube map's mip chain from level S below it (the level range holds S
// alone): each texel the mean of the 2^(L−S) × 2^(L−S) level-S texels it covers, which is what
// L − S rounds of glGenerateMipmap's 2×2 box filter give. The prefilter reads no level below its
// samples' lowest (render/cube_maps.cpp), so the levels between it and level 0 are skipped; the
// levels above come one at a time (S = L − 1, a single tap). Each tap sits on the corner shared
// by four level-S texels, where bilinear filtering weighs them 1/4 each. No tap crosses a face's
// edge, so the faces are read as the layers of a 2D array (a view of the cube map): the same
// texels and weights, without a cube lookup's face selection and llvmpipe's seamless filtering,
// which cost it about a third of each tap. FACTOR is compiled in, so the loops unroll.
// All six faces in one draw: cube_faces.geom gives the face.
// Variants: FACTOR=2 | FACTOR=8 | FACTOR=16
#ifndef FACTOR
#error FACTOR must be defined (2^(L-S))
#endif
flat in int g_face;
const int kFactor = FACTOR;    // 2^(L−S)
uniform float u_source_size;   // level S's face size
layout(binding = 3) uniform sampler2DArray u_source;  // the cube's faces as layers
layout(location = 0) out vec4 o_radiance;

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * kFactor;  // the block's first level-S texel
    int taps = kFactor / 2;
    vec3 sum = vec3(0.0);
    for (int j = 0; j < taps; ++j)
        for (int i = 0; i < taps; ++i) {
            vec2 corner = vec2(first + 2 * ivec2(i, j) + 1) / u_source_size;
            sum += textureLod(u_source, vec3(corner, float(g_face)), 0.0).rgb;
        }
    o_radiance = vec4(sum / float(taps * taps), 1.0);
}
