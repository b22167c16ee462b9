// The environment as the background, seen along each pixel's view ray (through the mirrors of
// the view: sky_from_clip carries R⁻¹).
// Variants: | LAYERED | DISPLAY_OUT
#ifdef LAYERED
in vec3 g_direction;
#else
in vec2 v_clip;
#endif
layout(binding = 2) uniform samplerCube u_environment;
layout(location = 0) out vec4 o_color;

void main() {
#ifdef LAYERED
    vec3 direction = g_direction;
#else
    vec3 direction = (view_block.sky_from_clip * vec4(v_clip, 1.0, 1.0)).xyz;
#endif
    vec3 radiance = textureLod(u_environment, direction, 0.0).rgb;
    o_color = vec4(radiance, 1.0);
#ifdef DISPLAY_OUT
    o_color.rgb = acesFit(max(radiance, vec3(0.0)));  // as mesh.frag's DISPLAY_OUT
#endif
}
