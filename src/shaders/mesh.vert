// Every mesh draw: world position through the model matrix, clip distances against the mirror
// planes of this view, then into the mirror world (R) and the camera (P · V).
// CLIP_PLANES: how many of the view's planes clip (View::clipPlaneCount), compiled in: llvmpipe's
// vertex path carries and clips every distance written, and the camera's view has none
// (render/programs.hpp has the measurements).
// Variants: CLIP_PLANES=0 | CLIP_PLANES=3 FAR_DEPTH | LAYERED CLIP_PLANES=0 | FLAT_MATERIAL CLIP_PLANES=3 LIGHT_COUNT=1 | FLAT_MATERIAL LAYERED CLIP_PLANES=0 LIGHT_COUNT=2 | FLAT_MATERIAL CLIP_PLANES=0 LIGHT_COUNT=3 | FLAT_MATERIAL MIRROR_SURFACE CLIP_PLANES=3 LIGHT_COUNT=1 | FLAT_MATERIAL MIRROR_TEXTURE LAYERED CLIP_PLANES=0 LIGHT_COUNT=2
#ifndef CLIP_PLANES
#error "CLIP_PLANES: the view's clip plane count, defined by render/programs.cpp"
#endif
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;  // xyz: ∂p/∂u; w: bitangent sign (glTF)
layout(location = 4) in vec2 a_uv1;      // glTF TEXCOORD_1
layout(location = 5) in vec4 a_color;    // glTF COLOR_0 (white without one)

// This draw's matrices, multiplied on the CPU once (render/draw_context.cpp drawMesh) rather than
// per vertex, and set in one call rather than five: on 1000 boxes (2,000 draws a frame) that
// took llvmpipe 108.3 M → 101.4 M instructions a frame.
uniform mat4 u_object[4];
#define u_model u_object[0]              // M: world space, where the clip planes are
#define u_mirror_from_model u_object[1]  // R · M: into the mirror world, where shading happens
#define u_clip_from_model u_object[2]    // P · V · R · M
// mat3(R) · (M⁻¹)ᵀ (R orthogonal, so it carries normals too) in columns 0–2 of the last;
// material.uv_scale (textures repeat) in its last column.
#define u_normal_matrix mat3(u_object[3])
#define u_uv_scale u_object[3][3].xy

// The mark, depth-reset, surface and scene passes are separate programs drawing the same
// triangles: without invariance a mirror's edge pixel could be INCR'd and never DECR'd.
invariant gl_Position;

out vec3 v_position;  // mirror-world space
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_tangent;   // mirror-world space, w: the bitangent's sign
out vec2 v_uv1;
out vec4 v_color;

#ifdef FLAT_MATERIAL
// The material's and the environment's constants, read here per vertex and handed on flat
// (render/programs.hpp surface_feature::kFlatMaterial says when, and why).
uniform vec3 u_color;
uniform float u_alpha;           // baseColorFactor's alpha
uniform vec3 u_emissive;
uniform float u_metallic;
uniform vec3 u_dielectric_f0;    // Material::dielectricF0(): KHR_materials_ior and _specular
uniform float u_dielectric_f90;  // Material::dielectricF90()
uniform vec3 u_env_radiance;     // a uniform environment's radiance
uniform float u_roughness;
uniform int u_alpha_mode;        // 0 OPAQUE, 1 MASK, 2 BLEND (glTF 2.0 §3.9.4)
uniform int u_env_specular;      // 0: no environment reflection (render.reflections off)
uniform int u_env_fresnel;       // render.fresnel
flat out vec4 v_base;        // u_color, u_alpha
flat out vec4 v_emission;    // u_emissive, u_metallic
flat out vec4 v_dielectric;  // u_dielectric_f0, u_dielectric_f90
flat out vec4 v_env;         // u_env_radiance, u_roughness
flat out vec4 v_switches;    // u_alpha_mode, u_env_specular, u_env_fresnel, u_fresnel (exact as floats)
#endif
#ifdef FLAT_MIRROR_BLEND
uniform float u_reflectivity;  // the mirror's blend over its reflection (mesh.frag)
uniform vec3 u_tint;
uniform int u_fresnel;
flat out vec4 v_mirror_blend;  // u_tint, u_reflectivity
#endif
#ifdef FLAT_VIEW
flat out vec4 v_eye;                              // view_block.eye_position
flat out vec4 v_light_position[LIGHT_COUNT];      // view_block.light_position
flat out vec4 v_light_color[LIGHT_COUNT];         // view_block.light_color
#endif
#if CLIP_PLANES > 0 && !defined(LAYERED)
out float gl_ClipDistance[CLIP_PLANES];
#endif

void main() {
    vec4 position = vec4(a_position, 1.0);
#if CLIP_PLANES > 0 && !defined(LAYERED)
    vec4 world = u_model * position;
    for (int i = 0; i < CLIP_PLANES; ++i) gl_ClipDistance[i] = dot(view_block.clip_planes[i], world);
#endif
    vec4 mirrored = u_mirror_from_model * position;
    v_position = mirrored.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_uv = a_uv * u_uv_scale;
    v_uv1 = a_uv1 * u_uv_scale;
    v_color = a_color;
#ifdef FLAT_MATERIAL
    v_base = vec4(u_color, u_alpha);
    v_emission = vec4(u_emissive, u_metallic);
    v_dielectric = vec4(u_dielectric_f0, u_dielectric_f90);
    v_env = vec4(u_env_radiance, u_roughness);
    v_switches = vec4(float(u_alpha_mode), float(u_env_specular), float(u_env_fresnel), 0.0);
#endif
#ifdef FLAT_MIRROR_BLEND
    v_switches.w = float(u_fresnel);
    v_mirror_blend = vec4(u_tint, u_reflectivity);
#endif
#ifdef FLAT_VIEW
    v_eye = view_block.eye_position;
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        v_light_position[i] = view_block.light_position[i];
        v_light_color[i] = view_block.light_color[i];
    }
#endif
    // A tangent lies in the surface, so it goes by the model matrix itself, not the normal
    // matrix. A transform with negative determinant (R, a negative scale) reverses the frame's
    // handedness: cross(Mn, Mt) = −M(n × t) for orthogonal M, so w flips to keep b = M b.
    mat3 to_mirror_world = mat3(u_mirror_from_model);
    v_tangent = vec4(to_mirror_world * a_tangent.xyz,
                     determinant(to_mirror_world) < 0.0 ? -a_tangent.w : a_tangent.w);
#ifdef LAYERED
    gl_Position = mirrored;  // the geometry shader projects it onto each cube face
#else
    gl_Position = u_clip_from_model * position;
#endif
#ifdef FAR_DEPTH
    // On the far plane (z = w): resets depth inside a mirror before its reflection is drawn.
    gl_Position.z = gl_Position.w;
#endif
}
