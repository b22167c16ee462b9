// Variants: RADIUS | AVERAGE | DOWNSAMPLE | BLUR
// A rough texture mirror's blur, in three small passes over its reflection texture:
//   RADIUS:  each texel's blur radius from its distance to the mirror plane, kept in alpha;
//   AVERAGE: (uniform blur only) the mean radius, into a 1×1 texture;
//   DOWNSAMPLE: a pyramid over that, colour averaged and radius the minimum of four;
//   BLUR:    a separable Gaussian along u_direction at half resolution, run twice (x, then y).
// A point at distance d from the plane, seen from an eye at distance e in front of it, is
// reflected by a lobe of angular spread γ at the mirror; its image spreads over t·γ at the
// point, seen from s + t away, where t / (s + t) = d / (d + e) along any ray (similar
// triangles through the plane). So the radius in pixels is f · γ · d / (d + e): zero where an
// object touches the mirror (contact hardening), growing with height. γ is the Gaussian that
// matches GGX's slope distribution at half its maximum: the marginal slope density
// (1 + x²/α²)^(−3/2) halves at x = 0.766 α, a Gaussian at 1.177 σ, and a reflected direction
// turns twice as far as the normal: γ = 2 · 0.651 α, α = roughness² (Walter et al. 2007).
layout(binding = 3) uniform sampler2D u_source;  // kSourceUnit: colour (RADIUS), or radius-carrying colour
layout(binding = 6) uniform sampler2D u_depth;   // kReflectionDepthUnit (RADIUS)
layout(binding = 7) uniform sampler2D u_average; // kReflectionAverageUnit (BLUR, uniform)
uniform vec2 u_extent;        // the reflection's size in texels (pooled textures are larger)
layout(location = 0) out vec4 o_color;

#ifdef RADIUS
uniform mat4 u_world_from_clip;  // inverse of the reflection's world-to-clip
uniform vec4 u_plane;            // the mirror plane, world space, positive on the eye's side
uniform float u_eye_distance;    // e: the eye (as the parent view sees it) to the plane
uniform float u_spread_pixels;   // f · γ: the radius in texels of a point infinitely far
uniform float u_max_radius;

void main() {
    ivec2 p = min(ivec2(gl_FragCoord.xy), ivec2(u_extent) - 1);  // the margin repeats the edge
    vec3 color = texelFetch(u_source, p, 0).rgb;
    float depth = texelFetch(u_depth, p, 0).r;
    float ratio = 1.0;  // the sky: d → ∞
    if (depth < 1.0) {
        vec2 ndc = (vec2(p) + 0.5) / u_extent * 2.0 - 1.0;
        vec4 world = u_world_from_clip * vec4(ndc, depth * 2.0 - 1.0, 1.0);
        // What the mirror shows lies in front of it, on the eye's side (the clip plane removed
        // the rest); its virtual image lies as far behind.
        float d = max(dot(u_plane, vec4(world.xyz / world.w, 1.0)), 0.0);
        ratio = d / (d + u_eye_distance);
    }
    o_color = vec4(color, min(u_spread_pixels * ratio, u_max_radius));
}
#endif

#ifdef AVERAGE
void main() {
    // 16 × 16 texel centres spread over the reflection: its mean radius.
    float sum = 0.0;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) sum += texelFetch(u_source, ivec2((vec2(i, j) + 0.5) / 16.0 * u_extent), 0).a;
    o_color = vec4(sum / 256.0);
}
#endif

#ifdef DOWNSAMPLE
// Sampling is limited to the level below the one drawn (its base level): texelFetch's level 0.
void main() {
    ivec2 size = textureSize(u_source, 0);
    ivec2 p = 2 * ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(u_source, min(p, size - 1), 0);
    vec4 b = texelFetch(u_source, min(p + ivec2(1, 0), size - 1), 0);
    vec4 c = texelFetch(u_source, min(p + ivec2(0, 1), size - 1), 0);
    vec4 d = texelFetch(u_source, min(p + ivec2(1, 1), size - 1), 0);
    o_color = vec4((a.rgb + b.rgb + c.rgb + d.rgb) * 0.25, min(min(a.a, b.a), min(c.a, d.a)));
}
#endif

#ifdef BLUR
uniform vec2 u_direction;  // (1, 0) or (0, 1), texels
uniform int u_uniform;     // 1: every texel blurred by the average radius, depth ignored
const int kTaps = 6;       // each side; the step widens with the radius

// Drawn at half resolution (level 1): positions and radii are in level-0 texels throughout.
void main() {
    vec2 p = gl_FragCoord.xy * 2.0;  // the level-1 texel's centre in level-0 texels
    vec2 size = vec2(textureSize(u_source, 0));
    vec4 centre = textureLod(u_source, p / size, 1.0);
    float sigma = u_uniform != 0 ? texelFetch(u_average, ivec2(0), 0).a : centre.a;
    if (sigma < 0.3) {
        o_color = centre;
        return;
    }
    float step_texels = max(2.0, 3.0 * sigma / float(kTaps));
    // Each tap reads the mip level at least as wide as the gap to the next one, so that a small
    // bright thing between taps is not missed or caught as a dot (one bilinear fetch: levels
    // are sampled nearest, not blended, which halves a software rasteriser's cost).
    float lod = ceil(log2(step_texels) - 0.01);
    vec3 sum = centre.rgb;
    float weight_sum = 1.0;
    for (int i = -kTaps; i <= kTaps; ++i) {
        if (i == 0) continue;
        float x = float(i) * step_texels;
        vec2 q = clamp(p + u_direction * x, vec2(1.0), u_extent - 1.0);
        vec4 s = textureLod(u_source, q / size, lod);
        float w = exp(-0.5 * x * x / (sigma * sigma));
        // Depth-aware (scatter as gather): a texel adds to its neighbour only as far as its own
        // blur reaches (one of its radii), so a sharp object near the plane does not bleed into
        // a blurred far one, and nothing reaches across a contact line.
        // The cut fades over one gap between taps, so that taps crossing an edge one by one
        // do not leave a step (a ghost of the edge) each.
        if (u_uniform == 0) w *= clamp((s.a - abs(x)) / step_texels + 1.0, 0.0, 1.0);
        sum += s.rgb * w;
        weight_sum += w;
    }
    o_color = vec4(sum / weight_sum, centre.a);
}
#endif
