// The renderer: the frame as a script of passes, mirrors recursing deepest level first.
#include "speculum/renderer.hpp"

#include <cassert>

#include "render/draw_context.hpp"
#include "render/mirror_pass.hpp"
#include "render/render_target.hpp"
#include "render/scene_pass.hpp"
#include "speculum/context.hpp"
#include "speculum/error.hpp"

namespace speculum {

struct Renderer::Impl {
    Programs programs;
    GpuScene gpu;
    RenderTarget target;
    ViewUniforms uniforms;
    Profiler profiler;
    FrameStats stats;
    std::size_t uploaded_meshes = 0, uploaded_textures = 0;
    bool uploaded = false;

    Impl() {
        using gl::ShaderSource;
        const ShaderSource vert{GL_VERTEX_SHADER, "shaders/mesh.vert"};
        const ShaderSource frag{GL_FRAGMENT_SHADER, "shaders/mesh.frag"};
        const ShaderSource depth{GL_FRAGMENT_SHADER, "shaders/depth.frag"};
        programs.surface = gl::Program({vert, frag});
        programs.mirror_surface = gl::Program({vert, frag}, {"MIRROR_SURFACE"});
        programs.depth_only = gl::Program({vert, depth});
        programs.depth_far = gl::Program({vert, depth}, {"FAR_DEPTH"});
    }

    void frame(const Scene& scene, int width, int height) {
        if (width <= 0 || height <= 0) throw Error("", "", "the image size must be positive");
        if (!uploaded || uploaded_meshes != scene.meshes.size() || uploaded_textures != scene.textures.size())
            upload(scene);
        const RenderOptions& options = scene.render;
        target.ensure(width, height, options.msaa);
        stats = {};
        profiler.beginFrame();
        uniforms.beginFrame();
        DrawContext ctx{scene, gpu, options, programs, uniforms, profiler, stats};

        target.bind();
        {
            ScopedPass pass(profiler, "clear");
            gl::apply(gl::PipelineState{});
            const glm::vec3 bg = scene.environment.color;
            glClearColor(bg.r, bg.g, bg.b, 1.0f);
            glClearDepth(1.0);
            glClearStencil(0);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        }
        drawView(ctx, cameraView(scene.camera, width, height));
    }

    void finishFrame() { stats.pass_times = profiler.endFrame(); }

    // Everything seen in `view`: first each mirror's reflection, recursively (deepest level
    // first), then the view's own objects, which cover the mirrors where they stand in front.
    void drawView(const DrawContext& ctx, const View& view) {
        const Scene& scene = ctx.scene;
        const RenderOptions& options = ctx.options;
        std::vector<bool> surface_drawn(scene.objects.size(), false);
        // The stencil counts levels in 8 bits; the scene loader caps max_depth well below that.
        if (options.reflections && view.level < options.max_depth) {
            for (std::size_t i = 0; i < scene.objects.size(); ++i) {
                const Object& object = scene.objects[i];
                if (!object.mirror || static_cast<int>(i) == view.mirror_object) continue;
                if (options.cull &&
                    !boxMayBeVisible(scene.objectBounds(object), object.modelMatrix(), view.cull_planes.data(),
                                     static_cast<int>(view.cull_planes.size())))
                    continue;
                ScreenRect rect = mirrorScreenRect(worldTriangles(scene, object), view).intersect(view.scissor);
                if (rect.empty()) continue;
                // Without the stencil nothing confines the reflection: it covers the whole view.
                if (!options.stencil) rect = {0, 0, view.width, view.height};
                const std::optional<View> reflected = reflectThrough(
                    view, object.worldMirrorPlane(), object.mirror->two_sided, static_cast<int>(i), rect, options);
                if (!reflected) continue;  // seen from behind: drawn as its base material below

                const MirrorPassInput in{view, object, view.level, rect};
                {
                    ScopedPass pass(profiler, "mirror_stencil");
                    runMirrorMark(ctx, in);
                    runMirrorDepthReset(ctx, in);
                }
                drawView(ctx, *reflected);
                {
                    ScopedPass pass(profiler, "mirror_surface");
                    runMirrorSurface(ctx, in);
                }
                surface_drawn[i] = true;
                stats.mirrors_drawn += 1;
                stats.passes += 3;
            }
        }
        ScopedPass pass(profiler, view.level == 0 ? "scene" : "reflected_scene");
        runScenePass(ctx, {view, view.level, surface_drawn});
        stats.passes += 1;
    }

    void upload(const Scene& scene) {
        gpu.upload(scene);
        uploaded_meshes = scene.meshes.size();
        uploaded_textures = scene.textures.size();
        uploaded = true;
    }
};

Renderer::Renderer() {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45)
        throw Error("", "", "OpenGL 4.5 core is needed, the current context has " + currentGlVersion());
    impl_ = std::make_unique<Impl>();
}

Renderer::~Renderer() = default;

void Renderer::upload(const Scene& scene) { impl_->upload(scene); }

FrameStats Renderer::render(const Scene& scene, int width, int height) {
    impl_->frame(scene, width, height);
    {
        ScopedPass pass(impl_->profiler, "resolve");
        impl_->target.resolve();
    }
    impl_->finishFrame();
    return impl_->stats;
}

Image Renderer::readImage() { return impl_->target.readResolved(); }

Image Renderer::renderImage(const Scene& scene, int width, int height) {
    render(scene, width, height);
    return readImage();
}

FrameStats Renderer::renderToFramebuffer(const Scene& scene, unsigned framebuffer, int width, int height) {
    impl_->frame(scene, width, height);
    {
        ScopedPass pass(impl_->profiler, "resolve");
        impl_->target.blitTo(framebuffer);
    }
    impl_->finishFrame();
    return impl_->stats;
}

void Renderer::finish() { glFinish(); }

void Renderer::setTimer(TimerKind kind) { impl_->profiler.setKind(kind); }

const FrameStats& Renderer::lastFrameStats() const { return impl_->stats; }

}  // namespace speculum
