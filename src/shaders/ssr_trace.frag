// The screen-space reflection trace (render/ssr_pass.hpp): each pixel's reflected ray marched
// through the Hi-Z pyramid in screen space (x, y in [0, 1], z the window depth, which is affine
// along the projected ray), after Uludag (GPU Pro 5) and FidelityFX SSSR's hierarchical raymarch:
// the ray advances to the nearer of its cell's far boundary and the cell's nearest depth; it
// climbs a level when it crossed the cell without meeting that depth and descends when it met it,
// and it has hit when it meets the depth at level 0 (the refinement at the finest level). A ray
// the hierarchy cannot finish in half of u_max_steps, or meets behind an object, is marched on
// linearly in the lookups left (the tail, below). Then the hit is validated (on screen, away from its origin, not the
// sky, not a back face, within u_thickness of the surface) into a confidence that also fades at
// the screen's edges. Reads this frame's lit opaque colour, blurred by roughness and distance.
layout(binding = 0) uniform sampler2D u_hiz;     // R32F, u_levels levels
layout(binding = 1) uniform sampler2D u_normal;  // world normal, roughness (0 normal: no surface)
layout(binding = 2) uniform sampler2D u_color;   // lit radiance and its box-filtered mip chain
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat4 u_inverse_projection;
uniform float u_near;
uniform vec2 u_size;
uniform int u_levels;
uniform int u_color_levels;
uniform float u_thickness;
uniform int u_max_steps;
uniform float u_max_roughness;
uniform int u_trace_scale;  // 2: this target is half the image's size, a ray per 2 × 2 pixels

layout(location = 0) out vec4 o_reflection;  // rgb radiance, a confidence
layout(location = 1) out float o_lookups;    // depth lookups this pixel's ray took (0: no ray)

vec3 viewFromScreen(vec2 uv, float depth) {
    vec4 p = u_inverse_projection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

vec3 screenFromView(vec3 p) {
    vec4 c = u_projection * vec4(p, 1.0);
    return c.xyz / c.w * 0.5 + 0.5;
}

float hiz(vec2 uv, int level) {
    ivec2 size = textureSize(u_hiz, level);
    ivec2 texel = clamp(ivec2(uv * u_size * exp2(-float(level))), ivec2(0), size - 1);
    return texelFetch(u_hiz, texel, level).r;
}

// The depth under screen point uv of the surface seen at pixel px: the plane through the pixel's
// depth with its stored normal, whose window depth is affine in screen space (1/z is, under a
// perspective projection). A ray leaving a surface at a grazing angle gains depth much faster per
// pixel than the surface does, so against the one depth at a pixel's centre it would pass behind
// its own surface within a pixel's footprint (rows of false hits); against the plane it does not.
// Returns the depth at uv and its gradient per unit of uv; without a normal (no surface), the
// pixel's depth, flat.
float planeDepth(vec3 p, vec3 n, vec2 uv) {
    vec3 d = viewFromScreen(uv, 0.5);  // a point on the eye ray through uv (the eye at the origin)
    float dn = dot(n, d);
    if (abs(dn) < 1e-6) return -1.0;
    return screenFromView(d * (dot(n, p) / dn)).z;
}
float surfaceDepth(ivec2 px, vec2 uv, out vec2 gradient) {
    gradient = vec2(0.0);
    float depth = texelFetch(u_hiz, px, 0).r;
    vec3 normal = texelFetch(u_normal, px, 0).xyz;
    if (depth >= 1.0 || dot(normal, normal) < 0.01) return depth;
    vec2 centre = (vec2(px) + 0.5) / u_size;
    vec3 n = normalize(mat3(u_view) * normal);
    vec3 p = viewFromScreen(centre, depth);
    float dx = planeDepth(p, n, centre + vec2(1.0 / u_size.x, 0.0));
    float dy = planeDepth(p, n, centre + vec2(0.0, 1.0 / u_size.y));
    if (dx < 0.0 || dy < 0.0) return depth;  // seen edge on
    gradient = vec2((dx - depth) * u_size.x, (dy - depth) * u_size.y);
    return depth + dot(gradient, uv - centre);
}

// The pixel under screen point uv, kept on the image.
ivec2 pixelAt(vec2 uv) { return clamp(ivec2(uv * u_size), ivec2(0), ivec2(u_size) - 1); }

// Whether the stored world normal at a pixel is a back face for the view-space ray direction r
// (no normal: no surface, not a back face).
bool backFaceFor(vec3 world_normal, vec3 r) {
    return dot(world_normal, world_normal) > 0.01 && dot(mat3(u_view) * world_normal, r) > 0.0;
}

// How far behind the surface of depth `surface` the screen point q lies, in view space.
float behindBy(vec3 q, float surface) {
    return length(viewFromScreen(q.xy, surface) - viewFromScreen(q.xy, q.z));
}

void main() {
    o_reflection = vec4(0.0);
    o_lookups = 0.0;
    // The ray of the block's first pixel (render.ssr_half_resolution: the four share it).
    ivec2 pixel = min(ivec2(gl_FragCoord.xy) * u_trace_scale, ivec2(u_size) - 1);
    vec4 nr = texelFetch(u_normal, pixel, 0);
    if (dot(nr.xyz, nr.xyz) < 0.01 || nr.w > u_max_roughness) return;
    float depth = texelFetch(u_hiz, pixel, 0).r;
    if (depth >= 1.0) return;

    vec2 uv = (vec2(pixel) + 0.5) / u_size;
    vec3 p = viewFromScreen(uv, depth);
    vec3 n = normalize(mat3(u_view) * normalize(nr.xyz));
    vec3 r = reflect(normalize(p), n);
    // The origin lifted off its surface by a pixel and a half's footprint: the depth buffer holds
    // one depth per pixel, a step the ray leaving a surface at a grazing angle would otherwise
    // meet within its first pixels (rows of false self-hits). Half a pixel's worth is the least
    // that clears the step, whatever the angle.
    p += n * (1.5 * 2.0 * -p.z / (u_projection[1][1] * u_size.y));
    // A point further along the ray, kept in front of the near plane, gives the screen direction.
    float len = -p.z;
    if (r.z > 0.0) len = min(len, 0.5 * (-p.z - u_near) / r.z);
    vec3 origin = screenFromView(p);
    vec3 direction = screenFromView(p + r * len) - origin;

    vec3 inv = vec3(direction.x != 0.0 ? 1.0 / direction.x : 1e30, direction.y != 0.0 ? 1.0 / direction.y : 1e30,
                    direction.z != 0.0 ? 1.0 / direction.z : 1e30);
    // The boundary the ray leaves a cell by, and a nudge past it (0.5 % of a pixel) so that the
    // next lookup lands in the next cell rather than back on the boundary (Uludag's crossing offset).
    vec2 floor_offset = vec2(direction.x < 0.0 ? 0.0 : 1.0, direction.y < 0.0 ? 0.0 : 1.0);
    vec2 uv_offset = 0.005 / u_size * vec2(direction.x < 0.0 ? -1.0 : 1.0, direction.y < 0.0 ? -1.0 : 1.0);

    // Out of the origin's own pixel first, so that it does not hit itself.
    vec2 plane = (floor(origin.xy * u_size) + floor_offset) / u_size + uv_offset;
    vec2 t_xy = (plane - origin.xy) * inv.xy;
    float t = min(t_xy.x, t_xy.y);
    vec3 position = origin + t * direction;

    int level = 0;
    int lookups = 0;
    bool left = false;
    bool passed_behind = false;  // the hierarchy met the ray behind an object
    // Half the lookups for the hierarchy, the rest for the linear tail below.
    int hiz_steps = u_max_steps / 2;
    while (lookups < hiz_steps && level >= 0) {
        if (any(lessThan(position, vec3(0.0))) || any(greaterThan(position, vec3(1.0)))) {
            left = true;  // off screen, or past the near or the far plane
            break;
        }
        vec2 resolution = u_size * exp2(-float(level));
        float surface;
        ++lookups;
        vec2 cell_plane = (floor(position.xy * resolution) + floor_offset) / resolution + uv_offset;
        vec3 ts;
        if (level == 0) {
            // The pixel's surface as a plane: where the ray meets it, if it approaches it.
            ivec2 px = pixelAt(position.xy);
            vec2 g;
            surface = surfaceDepth(px, position.xy, g);
            ts.xy = (cell_plane - origin.xy) * inv.xy;
            float approach = direction.z - dot(g, direction.xy);
            ts.z = approach > 0.0 ? t + (surface - position.z) / approach : 1e30;
        } else {
            surface = hiz(position.xy, level);
            ts = (vec3(cell_plane, surface) - origin) * inv;
            if (direction.z <= 0.0) ts.z = 1e30;  // a ray coming towards the eye never meets a depth from above
        }
        float t_min = min(min(ts.x, ts.y), ts.z);
        bool above = surface > position.z;
        bool crossed = t_min != ts.z && above;
        if (above) t = t_min;
        position = origin + t * direction;
        if (crossed) {
            level = min(level + 1, u_levels - 1);
        } else if (level > 0) {
            --level;
        } else {
            // At the finest level the ray met the depth: a hit, which the validation below
            // weighs by how far behind the surface it was found (FidelityFX stops here too, so a
            // floating object hides what lies behind it: a hole, not a streak). But the ray's own
            // surface met again (a grazing ray under the depth buffer's one depth per pixel: a
            // back face turned as the origin's) is no hit: the ray goes on over it.
            vec3 met = texelFetch(u_normal, pixelAt(position.xy), 0).xyz;
            bool own_surface = backFaceFor(met, r) &&
                               dot(normalize(met), normalize(nr.xyz)) > 0.95;
            if (!own_surface) {
                level = -1;
                // Met further behind than the thickness: it passed behind an object; the linear
                // tail follows it on. (Within it, a back face met is a miss: the validation.)
                if (behindBy(position, surface) > u_thickness) {
                    level = 0;
                    passed_behind = true;
                    break;
                }
            } else {
                t = min(ts.x, ts.y);
                position = origin + t * direction;
            }
        }
    }
    if (!left && level >= 0) {
        // The linear tail, for the rays the hierarchy cannot finish. A ray leaving a floor at a
        // grazing angle stays within a fraction of a pixel's depth of the floor row below it, the
        // nearest depth of every coarser cell on its way: the hierarchy descends and climbs about
        // once a pixel and runs out with most of the screen still ahead (rows of misses over the
        // nearer part of a glossy floor). And a ray met behind a surface by more than the
        // thickness has passed behind that object (the depth buffer has no back), where the
        // min-depth hierarchy cannot follow it. The rest of the ray, to where it leaves the screen
        // or the depth range, is marched in equal steps against each pixel's plane (surfaceDepth);
        // a crossing is refined by bisection, and it is a hit within the thickness, else the ray
        // goes on behind. Steps longer than a pixel can step over what is thinner than they are.
        vec3 exit_t = max((step(0.0, direction) - origin) * inv, (step(direction, vec3(0.0)) - origin) * inv);
        float t_exit = min(min(exit_t.x, exit_t.y), exit_t.z);
        const int kBisections = 6;
        int march = max((u_max_steps - lookups) * 3 / 4, 1);
        float dt = max((t_exit - t) / float(march), 0.0);
        float t_front = t;  // the last point found in front of the surfaces
        bool was_behind = passed_behind;
        while (lookups < u_max_steps) {
            float t_next = t + dt;
            if (t_next >= t_exit || dt <= 0.0) {
                left = true;
                break;
            }
            vec3 q = origin + t_next * direction;
            ivec2 px = pixelAt(q.xy);
            vec2 g;
            float surface = surfaceDepth(px, q.xy, g);
            ++lookups;
            vec3 met = texelFetch(u_normal, px, 0).xyz;
            bool under = q.z > surface && surface < 1.0;
            bool back = backFaceFor(met, r);
            // Under a back face turned as the origin's: the ray's own surface met again under its
            // one depth a pixel, over which it goes on, as in front.
            bool own = back && dot(normalize(met), normalize(nr.xyz)) > 0.95;
            bool behind = under && !own;
            // A crossing from in front, refined: within the thickness, a front face is a hit and a
            // back face a miss, as in the validation (what the ray meets is the back, not on
            // screen); further behind, the ray passed behind an object. While it stays behind,
            // there is nothing to meet.
            if (behind && !was_behind) {
                // The bisection keeps the depth under its point behind, so that no lookup is
                // taken twice; the face is judged where the refined point lies.
                float t_behind = t_next, d_behind = surface;
                ivec2 px_behind = px;
                for (int i = 0; i < kBisections && lookups < u_max_steps; ++i) {
                    float t_mid = 0.5 * (t_front + t_behind);
                    vec3 m = origin + t_mid * direction;
                    ivec2 mpx = pixelAt(m.xy);
                    float d = surfaceDepth(mpx, m.xy, g);
                    ++lookups;
                    if (m.z > d) {
                        t_behind = t_mid;
                        d_behind = d;
                        px_behind = mpx;
                    } else {
                        t_front = t_mid;
                    }
                }
                vec3 b = origin + t_behind * direction;
                if (behindBy(b, d_behind) <= u_thickness) {
                    vec3 met_behind = texelFetch(u_normal, px_behind, 0).xyz;
                    if (backFaceFor(met_behind, r)) break;
                    t = t_behind;
                    position = b;
                    level = -1;
                    break;
                }
            }
            if (!behind) t_front = t_next;
            was_behind = behind;
            t = t_next;
        }
    }
    o_lookups = float(lookups + 1);  // and the validation's
    if (left || level >= 0) return;  // off screen, or out of steps
    if (any(lessThan(position.xy, vec2(0.0))) || any(greaterThan(position.xy, vec2(1.0)))) return;
    // Not from the origin's own surface: at least two pixels away.
    if (all(lessThan(abs(position.xy - uv) * u_size, vec2(2.0)))) return;
    ivec2 hit_pixel = pixelAt(position.xy);
    vec2 hit_gradient;
    float hit_depth = surfaceDepth(hit_pixel, position.xy, hit_gradient);
    if (texelFetch(u_hiz, hit_pixel, 0).r >= 1.0) return;  // the sky: the environment answers
    vec3 hit_normal = texelFetch(u_normal, hit_pixel, 0).xyz;
    if (backFaceFor(hit_normal, r)) return;  // its back
    // How far behind the surface the ray was found: within the thickness it is the surface.
    float behind = behindBy(position, hit_depth);
    float confidence = 1.0 - smoothstep(0.0, u_thickness, behind);
    confidence *= confidence;
    vec2 fade = 0.05 * vec2(u_size.y / u_size.x, 1.0);
    vec2 border = smoothstep(vec2(0.0), fade, position.xy) * (1.0 - smoothstep(1.0 - fade, vec2(1.0), position.xy));
    confidence *= border.x * border.y;
    // The lobe's footprint where it lands: about distance × roughness² pixels across.
    float distance_px = length((position.xy - uv) * u_size);
    float footprint = distance_px * nr.w * nr.w;
    float lod = clamp(log2(max(footprint, 1.0)), 0.0, float(u_color_levels - 1));
    o_reflection = vec4(textureLod(u_color, position.xy, lod).rgb, confidence);
}
