// Builds the environment's radiance cube map, one face per draw: from six LDR face images
// (display-referred: fromDisplay gives the radiance that displays as the image) or from an
// equirectangular HDR panorama (linear radiance already).
in vec2 v_clip;
uniform int u_face;
uniform int u_source;  // 0: cube map faces, 1: equirectangular
layout(binding = 3) uniform samplerCube u_source_cube;
layout(binding = 4) uniform sampler2D u_source_equirect;
layout(location = 0) out vec4 o_radiance;

const float kPi = 3.14159265358979;

void main() {
    vec3 d = normalize(cubeFaceDirection(u_face, v_clip * 0.5 + 0.5));
    if (u_source == 0) {
        o_radiance = vec4(fromDisplay(textureLod(u_source_cube, d, 0.0).rgb), 1.0);
    } else {
        // Row 0 of the panorama is straight up (+y); its centre column looks along -z,
        // longitude growing towards +x.
        vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
        o_radiance = vec4(textureLod(u_source_equirect, uv, 0.0).rgb, 1.0);
    }
}
