// Level L of a radiance cube map's mip chain, straight from level 0: each texel the
// mean of the 2^L × 2^L level-0 texels it covers, which is what L rounds of glGenerateMipmap's
// 2×2 box filter give. The prefilter reads no level below its samples' lowest (render/
// cube_maps.cpp), so the levels between are skipped. Each tap sits on the corner shared by four
// level-0 texels, where bilinear filtering weighs them 1/4 each.
// All six faces in one draw: cube_faces.geom gives the face.
flat in int g_face;
uniform int u_factor;          // 2^L
uniform float u_source_size;   // level 0's face size
layout(binding = 3) uniform samplerCube u_source;
layout(location = 0) out vec4 o_radiance;

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * u_factor;  // the block's first level-0 texel
    int taps = u_factor / 2;
    vec3 sum = vec3(0.0);
    for (int j = 0; j < taps; ++j)
        for (int i = 0; i < taps; ++i) {
            vec2 corner = vec2(first + 2 * ivec2(i, j) + 1) / u_source_size;
            sum += textureLod(u_source, cubeFaceDirection(g_face, corner), 0.0).rgb;
        }
    o_radiance = vec4(sum / float(taps * taps), 1.0);
}
