// speculum_povray_export: writes a Speculum scene as POV-Ray 3.7 SDL, for timing `speculum trace`
// against POV-Ray on the same work (benchmarks/trace_vs_povray.sh, benchmarks/README.md).
//
//   speculum_povray_export [SCENE.json] -o scene.pov --size WxH [--set key=value]... [--shadowless]
//
// The same camera, the same triangles (every part as a mesh2 in world space, with the mesh's own
// normals), the same lights and the same reflection depth; materials only approximated. It is a
// benchmark of the same amount of work, not an image match: POV-Ray has no GGX, no environment
// lighting without radiosity (off here) and no tone mapping.
//
// Handedness: Speculum is right-handed (glm::lookAt), POV-Ray left-handed. Every position and
// direction is written with z negated; the camera's basis is negated the same way, so the
// mirrored world seen through the mirrored camera is the same image, the same way round.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "speculum/scene.hpp"
#include "speculum/scene_loader.hpp"

namespace {

struct Size {
    int width = 1280;
    int height = 720;
};

bool parseSize(const std::string& text, Size& size) {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X')) return false;
    if (w < 1 || h < 1 || w > 65536 || h > 65536) return false;
    size = {w, h};
    return true;
}

// Right-handed to POV-Ray's left-handed frame.
glm::vec3 pov(glm::vec3 v) { return {v.x, v.y, -v.z}; }

std::string num(double v) {
    if (!std::isfinite(v)) v = 0.0;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.7g", v);
    return buffer;
}

std::string vec(glm::vec3 v) { return "<" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ">"; }
std::string rgb(glm::vec3 c) { return "rgb " + vec(c); }

// Display-referred colours (the background, unlit materials) to linear: POV-Ray runs with
// assumed_gamma 1.0 and encodes its PNG as sRGB, with no tone mapping, so plain sRGB decoding.
glm::vec3 srgbToLinear(glm::vec3 c) {
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        const float y = std::fmax(0.0f, std::fmin(1.0f, c[i]));
        out[i] = y < 0.04045f ? y / 12.92f : std::pow((y + 0.055f) / 1.055f, 2.4f);
    }
    return out;
}

constexpr double kPi = 3.14159265358979323846;

std::string precise(glm::dvec3 v) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "<%.17g, %.17g, %.17g>", v.x, v.y, -v.z);  // z negated
    return buffer;
}

void writeCamera(std::ostream& out, const speculum::Camera& camera, const Size& size) {
    // glm::lookAt's basis, then glm::perspective's vertical field of view and aspect W/H; in
    // double precision and written in full, as POV-Ray checks that the vectors are perpendicular.
    const glm::dvec3 position(camera.position), target(camera.target), up_hint(camera.up);
    const glm::dvec3 forward = glm::normalize(target - position);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up_hint));
    const glm::dvec3 up = glm::cross(right, forward);
    const double aspect = double(size.width) / double(size.height);
    // up spans 1 unit of the image plane's height at distance 0.5 / tan(fov_y / 2).
    const double distance = 0.5 / std::tan(double(camera.fov_y_deg) * kPi / 360.0);
    out << "camera {\n"
        << "  perspective\n"
        << "  location " << precise(position) << "\n"
        << "  direction " << precise(forward * distance) << "\n"
        << "  right " << precise(right * aspect) << "\n"
        << "  up " << precise(up) << "\n"
        << "}\n\n";
}

void writeLights(std::ostream& out, const speculum::Scene& scene, bool shadowless) {
    for (const speculum::Light& light : scene.lights) {
        // Speculum lights diffuse as base / pi * E * cos; POV-Ray as diffuse * base * E * cos.
        glm::vec3 colour = light.color * light.intensity / float(kPi);
        if (light.type == speculum::LightType::Point) {
            // fade_power 2, fade_distance 1: POV-Ray attenuates by 2 / (1 + d^2); halving the
            // colour gives 1 / (1 + d^2), Speculum's 1 / d^2 away from the light.
            colour *= 0.5f;
            out << "light_source {\n  " << vec(pov(light.position)) << "\n  color " << rgb(colour)
                << "\n  fade_distance 1\n  fade_power 2\n";
        } else {
            // A parallel light from far along -direction, pointing along direction.
            const glm::vec3 d = glm::normalize(light.direction);
            const glm::vec3 at = scene.camera.target;
            out << "light_source {\n  " << vec(pov(at - d * 1000.0f)) << "\n  color " << rgb(colour)
                << "\n  parallel\n  point_at " << vec(pov(at)) << "\n";
        }
        if (shadowless) out << "  shadowless\n";
        out << "}\n";
    }
    out << "\n";
}

// The material as a POV-Ray texture. Textures (base colour, metallic-roughness) are dropped:
// POV-Ray would need the images and uv_mapping, and the work they add is a lookup per hit.
void writeTexture(std::ostream& out, const speculum::Material& m, const speculum::Object& object) {
    out << "  texture {\n";
    if (m.unlit) {
        out << "    pigment { " << rgb(srgbToLinear(m.color)) << " }\n"
            << "    finish { emission 1 diffuse 0 ambient 0 }\n  }\n";
        return;
    }
    const float metallic = std::fmax(0.0f, std::fmin(1.0f, m.metallic));
    const float roughness = std::fmax(0.0f, std::fmin(1.0f, m.roughness));
    // Blinn-Phong exponent for GGX alpha = roughness^2: 2 / alpha^2 - 2; POV-Ray's specular
    // `roughness` is 1 / exponent.
    const double alpha = std::fmax(double(roughness) * double(roughness), 0.03 * 0.03);
    const double exponent = std::fmax(2.0 / (alpha * alpha) - 2.0, 1.0);
    const double pov_roughness = std::fmax(1.0 / exponent, 0.0005);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), m.color, metallic);
    double diffuse = (1.0 - double(metallic)) * 0.96;
    glm::vec3 reflection(0.0f);
    if (metallic > 0.0f) reflection = m.color * metallic;  // metals reflect their base colour
    if (object.mirror) {
        // Speculum blends surface * (1 - w) + tint * w * reflected (render.blend, the tracer).
        // Fresnel mirrors keep their constant reflectivity here (POV-Ray's fresnel needs an ior).
        const float w = object.mirror->reflectivity;
        diffuse *= 1.0 - double(w);
        reflection = reflection * (1.0f - w) + object.mirror->tint * w;
    }
    out << "    pigment { " << rgb(m.color) << " }\n"
        << "    finish {\n"
        << "      ambient 0\n"
        << "      emission " << rgb(m.emissive) << "\n"
        << "      diffuse " << num(diffuse) << "\n"
        << "      specular " << num(double(std::fmax(f0.r, std::fmax(f0.g, f0.b))) * kPi) << " roughness "
        << num(pov_roughness) << "\n";
    if (reflection != glm::vec3(0.0f)) out << "      reflection { " << rgb(reflection) << " }\n";
    if (metallic > 0.0f) out << "      metallic " << num(metallic) << "\n";
    out << "    }\n  }\n";
}

struct Counts {
    long long triangles = 0;
    long long vertices = 0;
    int parts = 0;
};

void writeObjects(std::ostream& out, const speculum::Scene& scene, Counts& counts) {
    for (const speculum::Object& object : scene.objects) {
        for (std::size_t p = 0; p < object.parts.size(); ++p) {
            const speculum::MeshPart& part = object.parts[p];
            if (part.mesh < 0 || std::size_t(part.mesh) >= scene.meshes.size()) continue;
            const speculum::Mesh& mesh = scene.meshes[std::size_t(part.mesh)];
            if (mesh.indices.size() < 3 || mesh.vertices.empty()) continue;
            const glm::mat4 model = object.modelMatrix() * part.local;
            const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
            out << "// " << object.name << ", part " << p << "\nmesh2 {\n  vertex_vectors {\n    "
                << mesh.vertices.size();
            for (const speculum::Vertex& v : mesh.vertices)
                out << ",\n    " << vec(pov(glm::vec3(model * glm::vec4(v.position, 1.0f))));
            out << "\n  }\n  normal_vectors {\n    " << mesh.vertices.size();
            for (const speculum::Vertex& v : mesh.vertices) {
                glm::vec3 n = normal_matrix * v.normal;
                const float length = glm::length(n);
                n = length > 0.0f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
                out << ",\n    " << vec(pov(n));
            }
            const std::size_t triangles = mesh.indices.size() / 3;
            out << "\n  }\n  face_indices {\n    " << triangles;
            for (std::size_t t = 0; t < triangles; ++t)
                out << ",\n    <" << mesh.indices[3 * t] << ", " << mesh.indices[3 * t + 1] << ", "
                    << mesh.indices[3 * t + 2] << ">";
            out << "\n  }\n";
            writeTexture(out, part.material, object);
            out << "}\n\n";
            counts.triangles += static_cast<long long>(triangles);
            counts.vertices += static_cast<long long>(mesh.vertices.size());
            ++counts.parts;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Writes a Speculum scene as POV-Ray 3.7 SDL (the same camera, triangles, lights and "
                 "reflection depth) for timing against POV-Ray"};
    std::string scene_path, output, size_text = "1280x720";
    std::vector<std::string> overrides;
    bool shadowless = false;
    app.add_option("scene", scene_path, "scene JSON (default: the built-in default scene)");
    app.add_option("-o,--output", output, "the .pov file to write")->required();
    app.add_option("--size", size_text, "image size WxH, for the camera's aspect (default 1280x720)");
    app.add_option("--set", overrides, "override a scene key, as `speculum trace --set`");
    app.add_flag("--shadowless", shadowless,
                 "lights cast no shadow rays (Speculum's shading has no shadows; by default POV-Ray's "
                 "shadow tests stand in for the tracer's environment rays)");
    CLI11_PARSE(app, argc, argv);

    Size size;
    if (!parseSize(size_text, size)) {
        std::cerr << "speculum_povray_export: --size: expected WxH with W and H from 1 to 65536, got '"
                  << size_text << "'\n";
        return 2;
    }
    try {
        const speculum::Scene scene =
            scene_path.empty() ? speculum::loadDefaultScene(overrides) : speculum::loadScene(scene_path, overrides);
        std::ostringstream body;
        Counts counts;
        writeObjects(body, scene, counts);

        std::ofstream out(output, std::ios::binary);
        if (!out) {
            std::cerr << "speculum_povray_export: cannot write " << output << "\n";
            return 1;
        }
        int textured = 0;
        for (const speculum::Object& object : scene.objects)
            for (const speculum::MeshPart& part : object.parts)
                if (part.material.base_color_texture >= 0 || part.material.metallic_roughness_texture >= 0) ++textured;
        out << "// Written by speculum_povray_export from "
            << (scene_path.empty() ? std::string("the built-in default scene") : scene_path) << " for " << size.width
            << "x" << size.height << ".\n"
            << "// " << counts.parts << " meshes, " << counts.triangles << " triangles, " << counts.vertices
            << " vertices; " << scene.lights.size() << " lights; reflection depth " << scene.render.max_depth
            << ".\n"
            << "// Materials approximated (no GGX, no environment lighting, no tone mapping); textures dropped"
            << (textured > 0 ? " (" + std::to_string(textured) + " textured parts drawn in their base colour)" : "")
            << ".\n";
        if (scene.environment.kind != speculum::EnvironmentKind::Color)
            out << "// The environment map is replaced by its colour: POV-Ray traces the background as one colour.\n";
        out << "// Right-handed to left-handed: every z negated, the camera basis too (same image, same way round).\n"
            << "#version 3.7;\n\n"
            // A trace level per reflection, plus the camera ray.
            << "global_settings {\n  max_trace_level " << scene.render.max_depth + 1
            << "\n  assumed_gamma 1.0\n  ambient_light rgb 0\n}\n\n"
            << "background { " << rgb(srgbToLinear(scene.environment.color)) << " }\n\n";
        writeCamera(out, scene.camera, size);
        writeLights(out, scene, shadowless);
        out << body.str();
        out.close();
        if (!out) {
            std::cerr << "speculum_povray_export: writing " << output << " failed\n";
            return 1;
        }
        std::cerr << "speculum_povray_export: " << output << ": " << counts.parts << " meshes, " << counts.triangles
                  << " triangles, " << scene.lights.size() << " lights, max_trace_level "
                  << scene.render.max_depth + 1 << "\n";
    } catch (const std::exception& error) {
        std::cerr << "speculum_povray_export: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
