// Surfaces: glTF metallic-roughness under point and directional lights (GGX, Smith, Schlick),
// or unlit. With MIRROR_SURFACE, the mirror's own surface laid over its reflection through
// dual-source blending: result = surface · (1 − F) + reflection · F · tint.
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;

uniform vec3 u_color;
uniform float u_metallic;
uniform float u_roughness;
uniform vec3 u_emissive;
uniform int u_unlit;
uniform int u_has_base_color_texture;
uniform int u_has_metallic_roughness_texture;
layout(binding = 0) uniform sampler2D u_base_color_texture;  // kBaseColorUnit, sRGB
layout(binding = 1) uniform sampler2D u_metallic_roughness_texture;

#ifdef MIRROR_SURFACE
uniform float u_reflectivity;
uniform vec3 u_tint;
uniform int u_fresnel;
layout(location = 0, index = 0) out vec4 o_color;
layout(location = 0, index = 1) out vec4 o_reflection_weight;
#else
layout(location = 0) out vec4 o_color;
#endif

const float kPi = 3.14159265358979;

// Trowbridge-Reitz / GGX normal distribution, alpha = roughness² (Karis 2013).
float distributionGgx(float n_dot_h, float alpha) {
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith-Schlick geometry term with k = (roughness + 1)² / 8 for analytic lights (Karis 2013).
float geometrySmith(float n_dot_v, float n_dot_l, float roughness) {
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    return (n_dot_v / (n_dot_v * (1.0 - k) + k)) * (n_dot_l / (n_dot_l * (1.0 - k) + k));
}

vec3 fresnelSchlick(vec3 f0, float cos_theta) {
    return f0 + (1.0 - f0) * pow(1.0 - clamp(cos_theta, 0.0, 1.0), 5.0);
}

// Narkowicz's fit of the ACES filmic curve, then the sRGB transfer function.
vec3 toDisplay(vec3 c) {
    c = clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

vec3 shade(vec3 n, vec3 v, vec3 base, float metallic, float roughness) {
    vec3 f0 = mix(vec3(0.04), base, metallic);
    float n_dot_v = max(dot(n, v), 1e-4);
    float alpha = max(roughness * roughness, 1e-3);
    vec3 radiance_out = vec3(0.0);
    for (int i = 0; i < view_block.counts.x; ++i) {
        vec4 lp = view_block.light_position[i];
        vec3 l = lp.w > 0.5 ? lp.xyz - v_position : lp.xyz;
        float falloff = lp.w > 0.5 ? 1.0 / max(dot(l, l), 1e-4) : 1.0;
        l = normalize(l);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        vec3 h = normalize(l + v);
        vec3 f = fresnelSchlick(f0, dot(h, v));
        vec3 specular = distributionGgx(max(dot(n, h), 0.0), alpha) *
                        geometrySmith(n_dot_v, n_dot_l, roughness) * f / (4.0 * n_dot_v * n_dot_l);
        vec3 diffuse = (1.0 - f) * (1.0 - metallic) * base / kPi;
        radiance_out += (diffuse + specular) * view_block.light_color[i].rgb * falloff * n_dot_l;
    }
    return radiance_out + view_block.ambient.rgb * base * (1.0 - 0.5 * metallic);
}

void main() {
    vec3 base = u_color;
    if (u_has_base_color_texture != 0) base *= texture(u_base_color_texture, v_uv).rgb;
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;  // double-sided surfaces and the back of mirrors
    vec3 v = normalize(view_block.eye_position.xyz - v_position);

    vec3 surface;
    if (u_unlit != 0) {
        surface = base;  // exactly as given: no lighting, no tone mapping
    } else {
        float metallic = u_metallic;
        float roughness = u_roughness;
        if (u_has_metallic_roughness_texture != 0) {
            vec4 mr = texture(u_metallic_roughness_texture, v_uv);
            roughness *= mr.g;
            metallic *= mr.b;
        }
        surface = toDisplay(shade(n, v, base, metallic, clamp(roughness, 0.03, 1.0)) + u_emissive);
    }

#ifdef MIRROR_SURFACE
    float weight = u_reflectivity;
    if (u_fresnel != 0) weight = fresnelSchlick(vec3(u_reflectivity), dot(n, v)).r;
    o_color = vec4(surface * (1.0 - weight), 1.0);
    o_reflection_weight = vec4(u_tint * weight, 0.0);
#else
    o_color = vec4(surface, 1.0);
#endif
}
