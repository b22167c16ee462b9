// Debug lines in world space, seen by the view's camera.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
out vec3 v_color;

void main() {
    v_color = a_color;
    gl_Position = view_block.view_projection * vec4(a_position, 1.0);
}
