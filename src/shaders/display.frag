// The display transform, once per pixel at the end of the frame: every pass before it blends
// and resolves linear radiance (as light adds up), and only the finished image is tone mapped
// and encoded for the screen. Unlit surfaces and background colours, stored as fromDisplay of
// their colour, come out exactly as given.
layout(binding = 3) uniform sampler2D u_radiance;  // kSourceUnit: the resolved image
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(toDisplay(texelFetch(u_radiance, ivec2(gl_FragCoord.xy), 0).rgb), 1.0); }
