// Embedding libspeculum: build a scene in code (a red ball over a floor mirror), render it
// headless and save it. Build it against an installed Speculum with examples/embed/CMakeLists.txt.
#include <cstdio>

#include <speculum/speculum.hpp>

int main(int argc, char** argv) {
    const char* output = argc > 1 ? argv[1] : "embed-example.png";
    try {
        // Start from JSON text: the same format as scene files (docs/scene-format.md).
        speculum::Scene scene = speculum::parseScene(R"({
            "camera": {"position": [0, 1.5, 4], "target": [0, 0.3, 0]},
            "lights": [{"type": "point", "position": [2, 3, 2], "intensity": 12}],
            "objects": [
              {"name": "mirror", "shape": "quad", "size": [3, 3],
               "transform": {"rotate": [-90, 0, 0]}, "mirror": {"reflectivity": 0.8}},
              {"name": "ball", "shape": "sphere", "radius": 0.4,
               "transform": {"translate": [0, 0.6, 0]}, "material": {"color": [0.9, 0.1, 0.1]}}
            ]})", "example", ".");
        // ...then edit it as plain data: move the ball, change a switch.
        scene.objects[1].transform.translate.x = 0.4f;
        scene.render.max_depth = 1;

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
