// One level of the Hi-Z pyramid (render/ssr_pass.hpp): each texel the minimum, the nearest, of
// the 2 × 2 texels below it. Where the level below has an odd width (height), the last column
// (row) of this level also takes the extra column (row) below, so that every texel below lies
// under one texel above and a texel never claims more depth than what it covers. With u_copy,
// level 0: the depth buffer itself.
layout(binding = 0) uniform sampler2D u_below;  // the level below alone (its level range), or the depth
uniform int u_copy;
layout(location = 0) out float o_depth;

ivec2 g_size;
float below(ivec2 p) { return texelFetch(u_below, min(p, g_size - 1), 0).r; }

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    g_size = textureSize(u_below, 0);
    if (u_copy != 0) {
        o_depth = below(p);
        return;
    }
    ivec2 q = 2 * p;
    float d = min(min(below(q), below(q + ivec2(1, 0))), min(below(q + ivec2(0, 1)), below(q + ivec2(1, 1))));
    bool extra_x = (g_size.x & 1) == 1 && g_size.x > 1 && p.x == g_size.x / 2 - 1;
    bool extra_y = (g_size.y & 1) == 1 && g_size.y > 1 && p.y == g_size.y / 2 - 1;
    if (extra_x) d = min(d, min(below(q + ivec2(2, 0)), below(q + ivec2(2, 1))));
    if (extra_y) d = min(d, min(below(q + ivec2(0, 2)), below(q + ivec2(1, 2))));
    if (extra_x && extra_y) d = min(d, below(q + ivec2(2, 2)));
    o_depth = d;
}
