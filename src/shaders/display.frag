// The display transform, once per pixel at the end of the frame: every pass before it blends
// and resolves linear radiance (as light adds up), and only the finished image is tone mapped
// and encoded for the screen. Unlit surfaces and background colours, stored as fromDisplay of
// their colour, come out as given (to the rounding of the store's sRGB encoding: one 8-bit step
// at most, measured on llvmpipe against the shader's own transfer function).
layout(binding = 3) uniform sampler2D u_radiance;  // kSourceUnit: the resolved image
layout(location = 0) out vec4 o_color;

// The sRGB transfer function of toDisplay is the target's (an sRGB attachment written with
// GL_FRAMEBUFFER_SRGB, render/render_target.cpp): only the tone curve is computed here.
void main() { o_color = vec4(acesFit(max(texelFetch(u_radiance, ivec2(gl_FragCoord.xy), 0).rgb, vec3(0.0))), 1.0); }
