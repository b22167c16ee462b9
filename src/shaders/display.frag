// The display transform, once per pixel at the end of the frame: every pass before it blends
// and resolves linear radiance (as light adds up), and only the finished image is tone mapped
// and encoded for the screen. Unlit surfaces and background colours, stored as fromDisplay of
// their colour, come out as given (to the rounding of the store's sRGB encoding: one 8-bit step
// at most, measured on llvmpipe against the shader's own transfer function).
// With SAMPLES (the sample count, > 1), the multisampled radiance is averaged here, in the same
// pass: one read of the samples and one store of the displayed pixel, where a resolve blit
// first would store the average and read it back (39 M of the sphere grid's 1054 M instructions
// a frame at 1280x720, 4x MSAA, on llvmpipe).
// Variants: | SAMPLES=2 | SAMPLES=4 | SAMPLES=8
#ifdef SAMPLES
layout(binding = 3) uniform sampler2DMS u_radiance;  // kSourceUnit: the multisampled image
#else
layout(binding = 3) uniform sampler2D u_radiance;  // kSourceUnit: the one-sample image
#endif
layout(location = 0) out vec4 o_color;

vec3 radianceHere() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef SAMPLES
    // The box filter a resolve blit applies: the samples' sum in order, times 1/N (exact for
    // N a power of two), cut to the half floats a resolved RGBA16F texture would hold, so that
    // the image is the one a blit and a separate display pass make. The cut truncates, as
    // llvmpipe's store does (GL leaves the rounding to the implementation; it matters only
    // below an 8-bit step): its images come out byte for byte the same.
    vec3 sum = texelFetch(u_radiance, pixel, 0).rgb;
    for (int i = 1; i < SAMPLES; ++i) sum += texelFetch(u_radiance, pixel, i).rgb;  // a constant bound: unrolled
    vec3 mean = sum * (1.0 / float(SAMPLES));
    return uintBitsToFloat(floatBitsToUint(mean) & 0xFFFFE000u);  // 23 − 10 mantissa bits dropped
#else
    return texelFetch(u_radiance, pixel, 0).rgb;
#endif
}

// The sRGB transfer function of toDisplay is the target's (an sRGB attachment written with
// GL_FRAMEBUFFER_SRGB, render/render_target.cpp): only the tone curve is computed here.
void main() { o_color = vec4(acesFit(max(radianceHere(), vec3(0.0))), 1.0); }
