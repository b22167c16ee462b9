// Debug lines: their colour, as radiance (the display transform comes at the end of the frame).
in vec3 v_color;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(v_color, 1.0); }
