// The full-screen triangle on all six faces of a layered cube map attachment in one draw, the
// face in gl_Layer and g_face: one draw and one framebuffer a level instead of six (llvmpipe
// rasterises every framebuffer as a scene of its own). probe_bench's prefilter measured 6.9 →
// 6.2 ms at 128² and 12.2 → 11.1 ms at 256² (medians of 5).
layout(triangles, invocations = 6) in;
layout(triangle_strip, max_vertices = 3) out;

in vec2 v_clip[];
out vec2 g_clip;
flat out int g_face;

void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Layer = gl_InvocationID;
        gl_Position = gl_in[i].gl_Position;
        g_clip = v_clip[i];
        g_face = gl_InvocationID;
        EmitVertex();
    }
    EndPrimitive();
}
