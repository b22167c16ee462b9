// The full-screen triangle on the faces of a layered cube map attachment named in u_face_mask
// (all six, or round robin's one), in one draw, the face in gl_Layer and g_face: one draw and one
// framebuffer a level instead of one a face (llvmpipe rasterises every framebuffer as a scene of
// its own, and waits for it before a level drawn there is read). With the radiance chain drawn
// this way too, probe_bench's prefilter pass took 6.7 → 4.9 ms with a 128² probe and 12.2 →
// 10.0 ms at 256² (medians of five rounds).
layout(triangles, invocations = 6) in;
layout(triangle_strip, max_vertices = 3) out;

in vec2 v_clip[];
uniform int u_face_mask;  // the faces drawn: bit f for face f
out vec2 g_clip;
flat out int g_face;

void main() {
    if (((u_face_mask >> gl_InvocationID) & 1) == 0) return;
    for (int i = 0; i < 3; ++i) {
        gl_Layer = gl_InvocationID;
        gl_Position = gl_in[i].gl_Position;
        g_clip = v_clip[i];
        g_face = gl_InvocationID;
        EmitVertex();
    }
    EndPrimitive();
}
