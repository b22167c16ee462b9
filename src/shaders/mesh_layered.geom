// Single-pass cube map capture: each triangle is sent to every face whose frustum may see its
// object (u_face_mask), gl_Layer selecting the face.
layout(triangles, invocations = 6) in;
layout(triangle_strip, max_vertices = 3) out;

uniform mat4 u_face_view_projection[6];
uniform int u_face_mask;

in vec3 v_position[];
in vec3 v_normal[];
in vec2 v_uv[];
in vec4 v_tangent[];
in vec2 v_uv1[];
in vec4 v_color[];
#ifdef FLAT_VIEW
flat in vec4 v_eye[];
flat in vec4 v_light_position[][LIGHT_COUNT];
flat in vec4 v_light_color[][LIGHT_COUNT];
flat out vec4 g_eye;
flat out vec4 g_light_position[LIGHT_COUNT];
flat out vec4 g_light_color[LIGHT_COUNT];
#endif
#ifdef FLAT_MATERIAL
flat in vec4 v_base[];
flat in vec4 v_emission[];
flat in vec4 v_dielectric[];
flat in vec4 v_env[];
flat in vec4 v_switches[];
#endif
#ifdef FLAT_MIRROR_BLEND
flat in vec4 v_mirror_blend[];
flat out vec4 g_mirror_blend;
#endif
out vec3 g_position;
out vec3 g_normal;
out vec2 g_uv;
out vec4 g_tangent;
out vec2 g_uv1;
out vec4 g_color;
#ifdef FLAT_MATERIAL
flat out vec4 g_base;
flat out vec4 g_emission;
flat out vec4 g_dielectric;
flat out vec4 g_env;
flat out vec4 g_switches;
#endif

void main() {
    if ((u_face_mask & (1 << gl_InvocationID)) == 0) return;
    for (int i = 0; i < 3; ++i) {
        gl_Layer = gl_InvocationID;
        gl_Position = u_face_view_projection[gl_InvocationID] * gl_in[i].gl_Position;
        g_position = v_position[i];
        g_normal = v_normal[i];
        g_uv = v_uv[i];
        g_tangent = v_tangent[i];
        g_uv1 = v_uv1[i];
        g_color = v_color[i];
#ifdef FLAT_MATERIAL
        g_base = v_base[i];
        g_emission = v_emission[i];
        g_dielectric = v_dielectric[i];
        g_env = v_env[i];
        g_switches = v_switches[i];
#endif
#ifdef FLAT_MIRROR_BLEND
        g_mirror_blend = v_mirror_blend[i];
#endif
#ifdef FLAT_VIEW
        g_eye = v_eye[i];
        g_light_position = v_light_position[i];
        g_light_color = v_light_color[i];
#endif
        EmitVertex();
    }
    EndPrimitive();
}
