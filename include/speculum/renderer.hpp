// The renderer: draws a Scene with its camera and `render` options, planar mirrors included,
// into an image or into a framebuffer of the caller's GL context.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "speculum/image.hpp"
#include "speculum/scene.hpp"

namespace speculum {

enum class TimerKind {
    None,  // no per-pass timing (fastest)
    Gpu,   // GL timer queries around each pass
    Wall,  // wall clock with glFinish before and after each pass (software rasterisers)
};

struct PassTime {
    std::string name;
    double ms = 0.0;
};

struct FrameStats {
    int passes = 0;          // passes run (scene, stencil marks, reflected scenes, surfaces, ...)
    int draw_calls = 0;
    long long triangles = 0;
    int culled_objects = 0;  // objects skipped by frustum culling, all views together
    long long culled_triangles = 0;  // triangles of drawn objects' clusters skipped (render.cull)
    int mirrors_drawn = 0;   // reflections rendered, all levels together
    std::vector<PassTime> pass_times;  // summed by name, in first-use order; empty for None
};

// What a probe sees: its cube map's six faces (+X, −X, +Y, −Y, +Z, −Z) as display images, each
// with row 0 at texel row t = 0 (the orientation cube map face images are loaded in).
struct ProbeImages {
    std::string object;
    std::array<Image, 6> faces;
};

class Renderer {
public:
    // Needs a current OpenGL 4.5 core context (a HeadlessContext or the caller's window).
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads the scene's meshes and textures. The one upload policy: call it before the first
    // frame and again whenever meshes or textures are added, removed or edited; transforms,
    // materials, lights, camera and options are read at every frame and need none. A frame
    // whose scene holds a different number of meshes or textures than the last upload throws
    // speculum::Error instead of drawing stale geometry (or silently uploading again).
    void upload(const Scene& scene);

    // Renders a frame into the renderer's own target (multisampled, then resolved).
    FrameStats render(const Scene& scene, int width, int height);
    // The last frame rendered by render(), read back.
    Image readImage();
    // render() then readImage().
    Image renderImage(const Scene& scene, int width, int height);

    // Renders a frame and blits it into `framebuffer` (0: the default framebuffer) at
    // [0, width) × [0, height).
    FrameStats renderToFramebuffer(const Scene& scene, unsigned framebuffer, int width, int height);

    // Each probe's current cube map, named by its object in `scene`: the scene last rendered.
    // Throws speculum::Error when `scene` does not hold the probes that frame rendered.
    std::vector<ProbeImages> probeImages(const Scene& scene);
    // Depth lookups each pixel's screen-space reflection ray took in the last frame with
    // render.ssr, one per traced pixel (a read-back: for tests and benchmarks).
    std::vector<float> ssrLookups() const;

    // Waits until the GL has finished every frame rendered so far.
    void finish();

    // How the next frames time their passes.
    void setTimer(TimerKind kind);

    // Records GL errors through a KHR_debug callback; a frame (or upload) that made one then
    // throws speculum::Error naming the pass and the driver's message. On by default in debug
    // builds; SPECULUM_GL_DEBUG=1 (or 0) in the environment overrides the default.
    void setGlDebug(bool enabled);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace speculum
