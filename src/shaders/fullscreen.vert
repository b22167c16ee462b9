// A triangle covering the viewport, drawn with three vertices and no buffers; v_clip is its
// clip-space position (x, y in [-1, 1]).
out vec2 v_clip;

void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    v_clip = p;
    gl_Position = vec4(p, 1.0, 1.0);  // on the far plane (z = w): the sky is behind everything
}
