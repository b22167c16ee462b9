// One flat colour laid over the image at a fixed weight, through dual-source blending
// (dst = src0 + src1 · dst): debug overlays such as the stencil levels view. Blended in radiance,
// like everything before the display transform.
uniform vec3 u_color;  // radiance
uniform float u_weight;  // share of u_color in the result, 0..1

layout(location = 0, index = 0) out vec4 o_color;
layout(location = 0, index = 1) out vec4 o_keep;

void main() {
    o_color = vec4(u_color * u_weight, 0.0);
    o_keep = vec4(vec3(1.0 - u_weight), 1.0);
}
