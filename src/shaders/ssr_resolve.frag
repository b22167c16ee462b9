// The one resolver of reflections (render/ssr_pass.hpp), per pixel of the camera's view: a planar
// mirror (stencil or texture) keeps its own reflection; elsewhere the surface shader already
// added F_env · fallback (its probe or the environment), and the traced reflection replaces that
// by its confidence: colour += confidence · F_env · (ssr − fallback), fading out as roughness
// nears render.ssr_max_roughness. With u_debug, the reflection-source view instead: magenta a
// planar mirror, orange a probe, blue the environment, green SSR over them by its confidence,
// dark grey the sky, grey an unlit surface.
layout(binding = 0) uniform sampler2D u_depth;       // the Hi-Z pyramid's level 0
layout(binding = 1) uniform sampler2D u_normal;      // world normal, roughness
layout(binding = 3) uniform sampler2D u_weight;      // F_env, source (mesh.frag SSR_GBUFFER)
layout(binding = 4) uniform sampler2D u_fallback;    // the probe or environment reflection
layout(binding = 5) uniform sampler2D u_reflection;  // the trace: radiance, confidence
uniform float u_max_roughness;
uniform int u_debug;
uniform int u_trace_scale;  // the trace's texels are u_trace_scale pixels square
layout(location = 0) out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 nr = texelFetch(u_normal, pixel, 0);
    vec4 weight = texelFetch(u_weight, pixel, 0);
    vec4 traced = texelFetch(u_reflection, pixel / u_trace_scale, 0);
    float source = weight.a;  // averaged over samples at edges: read to the nearest
    bool lit = source > 0.375 && dot(nr.xyz, nr.xyz) > 0.01;
    float fade = u_max_roughness > 0.0 ? 1.0 - smoothstep(0.75 * u_max_roughness, u_max_roughness, nr.w)
                                       : (nr.w <= 0.0 ? 1.0 : 0.0);
    float confidence = lit && nr.w <= u_max_roughness ? traced.a * fade : 0.0;
    if (u_trace_scale > 1) {
        // The block's ray left from its first pixel (ssr_trace.frag): a pixel of another surface
        // in the block (across an object's edge) does not take it, and keeps its fallback.
        ivec2 traced_pixel = min((pixel / u_trace_scale) * u_trace_scale, textureSize(u_normal, 0) - 1);
        vec3 traced_normal = texelFetch(u_normal, traced_pixel, 0).xyz;
        if (dot(traced_normal, traced_normal) < 0.01 || dot(normalize(traced_normal), normalize(nr.xyz)) < 0.95)
            confidence = 0.0;
    }
    if (u_debug == 0) {
        o_color = vec4(confidence * weight.rgb * (traced.rgb - texelFetch(u_fallback, pixel, 0).rgb), 0.0);
        return;
    }
    vec3 c;
    if (source < 0.125) c = texelFetch(u_depth, pixel, 0).r < 1.0 ? vec3(1.0, 0.0, 1.0) : vec3(0.15);
    else if (!lit) c = vec3(0.5);
    else c = mix(source > 0.875 ? vec3(1.0, 0.55, 0.0) : vec3(0.1, 0.3, 1.0), vec3(0.0, 1.0, 0.0), confidence);
    o_color = vec4(fromDisplay(c), 1.0);
}
