// Embedding libspeculum: build a scene in code (a red ball and a blue box over a floor mirror),
// render it headless and save it. Build it against an installed Speculum with
// examples/embed/CMakeLists.txt.
#include <cstdio>

#include <speculum/speculum.hpp>

int main(int argc, char** argv) {
    const char* output = argc > 1 ? argv[1] : "embed-example.png";
    try {
        speculum::Scene scene;
        scene.camera.position = {0.0f, 1.5f, 4.0f};
        scene.camera.target = {0.0f, 0.3f, 0.0f};

        speculum::Light lamp;
        lamp.position = {2.0f, 3.0f, 2.0f};
        lamp.intensity = 12.0f;
        scene.lights.push_back(lamp);

        // The floor: a quad (front face +Z) turned to face up. makeMirror fits the mirror plane
        // to the geometry, and throws speculum::Error if it is not flat.
        speculum::Transform floor;
        floor.rotate_deg = {-90.0f, 0.0f, 0.0f};
        speculum::Object& mirror = speculum::addObject(scene, "mirror", speculum::makeQuad({3.0f, 3.0f}), {}, floor);
        speculum::Mirror reflective;
        reflective.reflectivity = 0.8f;
        speculum::makeMirror(scene, mirror, reflective);

        speculum::Material red;
        red.color = {0.9f, 0.1f, 0.1f};
        speculum::Transform above;
        above.translate = {0.4f, 0.6f, 0.0f};
        speculum::addObject(scene, "ball", speculum::makeSphere(0.4f), red, above);

        speculum::Material blue;
        blue.color = {0.1f, 0.2f, 0.8f};
        speculum::Transform beside;
        beside.translate = {-0.7f, 0.25f, -0.4f};
        beside.rotate_deg = {0.0f, 30.0f, 0.0f};
        speculum::addObject(scene, "box", speculum::makeBox({0.5f, 0.5f, 0.5f}), blue, beside);

        scene.render.max_depth = 1;  // the render switches are plain data too

        speculum::HeadlessContext context;  // or make your own window's context current
        speculum::Renderer renderer;
        renderer.upload(scene);
        speculum::writePng(renderer.renderImage(scene, 640, 360), output);
        std::printf("wrote %s with %s\n", output, context.renderer().c_str());
    } catch (const speculum::Error& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
