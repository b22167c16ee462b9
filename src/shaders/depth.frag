// Depth and stencil only (mirror marks and depth resets): no colour is written.
// With ALPHA_TEST, a shadow caster of a MASK or BLEND part (render/shadow_maps.cpp): cut where
// mesh.frag's alpha, baseColorFactor's × COLOR_0's × the base colour texture's, is below the
// cutoff (glTF 2.0 §3.9.4), so that light passes where the surface is not drawn. A variant of
// its own: opaque casters keep the program that reads nothing.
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

void main() {
#ifdef ALPHA_TEST
    float alpha = u_alpha * v_color.a;
    if (u_has_base_color_texture != 0) {
        vec2 uv = u_base_color_uv_set == 1 ? v_uv1 : v_uv;
        alpha *= texture(u_base_color_texture, (u_base_color_uv_transform * vec3(uv, 1.0)).xy).a;
    }
    if (alpha < u_alpha_cutoff) discard;
#endif
}
