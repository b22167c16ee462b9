// Debug lines: their colour (radiance) through the display transform.
in vec3 v_color;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(toDisplay(v_color), 1.0); }
