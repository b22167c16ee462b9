// Depth and stencil only (mirror marks, shadow casters): no colour is written. With BACKGROUND
// (a mirror's mark, or its depth reset in the stencil levels view), the view's background too: a
// reflection starts from what it sees where nothing is, as the image starts from its clear
// colour, not from whatever the parent view or an earlier mirror left in those pixels (the sky
// pass covers it where the environment is a cube).
// With ALPHA_TEST, a shadow caster of a MASK or BLEND part (render/shadow_maps.cpp): cut where
// mesh.frag's alpha, baseColorFactor's × COLOR_0's × the base colour texture's, is below the
// cutoff (glTF 2.0 §3.9.4), so that light passes where the surface is not drawn. A variant of
// its own: opaque casters keep the program that reads nothing.
// Variants: ALPHA_TEST | BACKGROUND | ALPHA_TEST BACKGROUND
#ifdef ALPHA_TEST
in vec2 v_uv;
in vec2 v_uv1;
in vec4 v_color;
uniform float u_alpha;          // baseColorFactor's alpha
uniform float u_alpha_cutoff;   // MASK: alphaCutoff; BLEND: 0.5
uniform int u_has_base_color_texture;
uniform mat3 u_base_color_uv_transform;  // its KHR_texture_transform
uniform int u_base_color_uv_set;         // 0: v_uv, 1: v_uv1
layout(binding = 0) uniform sampler2D u_base_color_texture;  // kBaseColorUnit
#endif

#ifdef BACKGROUND
uniform vec3 u_background;  // radiance
layout(location = 0) out vec4 o_color;
#endif

void main() {
#ifdef BACKGROUND
    o_color = vec4(u_background, 1.0);
#endif
#ifdef ALPHA_TEST
    float alpha = u_alpha * v_color.a;
    if (u_has_base_color_texture != 0) {
        vec2 uv = u_base_color_uv_set == 1 ? v_uv1 : v_uv;
        alpha *= texture(u_base_color_texture, (u_base_color_uv_transform * vec3(uv, 1.0)).xy).a;
    }
    if (alpha < u_alpha_cutoff) discard;
#endif
}
