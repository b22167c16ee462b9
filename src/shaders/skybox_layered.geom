// The background on all six faces in one pass (layered probe capture).
layout(triangles, invocations = 6) in;
layout(triangle_strip, max_vertices = 3) out;

in vec2 v_clip[];
uniform mat4 u_face_sky_from_clip[6];
out vec3 g_direction;

void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Layer = gl_InvocationID;
        gl_Position = gl_in[i].gl_Position;
        g_direction = (u_face_sky_from_clip[gl_InvocationID] * vec4(v_clip[i], 1.0, 1.0)).xyz;
        EmitVertex();
    }
    EndPrimitive();
}
