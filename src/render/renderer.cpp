// The renderer: the frame as a script of passes, mirrors recursing deepest level first.
#include "speculum/renderer.hpp"

#include "render/cube_maps.hpp"
#include "render/debug_pass.hpp"
#include "render/display.hpp"
#include "render/draw_context.hpp"
#include "render/probe_pass.hpp"
#include "render/mirror_pass.hpp"
#include "render/render_target.hpp"
#include "render/scene_pass.hpp"
#include "speculum/context.hpp"
#include "speculum/error.hpp"

#include <cstdlib>
#include <string>

namespace speculum {

struct Renderer::Impl {
    Programs programs;
    GpuScene gpu;
    RenderTarget target;
    ViewUniforms uniforms;
    Profiler profiler;
    FrameStats stats;
    CubePasses cube_passes;
    std::optional<RadianceCube> environment_cube;  // cube map and equirect environments
    glm::vec3 environment_radiance{0.0f};          // a colour environment as radiance
    std::vector<ProbeState> probes;
    std::vector<EnvironmentSource> environments;   // per object, this frame
    std::vector<std::string> probe_names;          // object names of the last frame's scene
    std::vector<View> reflected_views;             // this frame's, for the frusta debug view
    ReflectedFrustaPass frusta_pass;
    std::size_t uploaded_meshes = 0, uploaded_textures = 0;
    bool uploaded = false;

    Impl() {
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        profiler.debugOutput().setEnabled(glDebugWanted());
    }

    // Debug builds record GL errors by default; SPECULUM_GL_DEBUG=0 or 1 overrides.
    static bool glDebugWanted() {
        if (const char* env = std::getenv("SPECULUM_GL_DEBUG")) return std::string(env) != "0";
#ifdef NDEBUG
        return false;
#else
        return true;
#endif
    }

    // With GL debugging on, any GL error of the frame (or upload) fails it, naming the pass.
    void throwOnGlErrors(const char* when) {
        const std::vector<std::string> errors = profiler.debugOutput().takeErrors();
        if (errors.empty()) return;
        std::string message = std::to_string(errors.size()) + " GL error(s) " + when + ", the first " + errors.front();
        throw Error("", "GL", message);
    }

    void frame(const Scene& scene, int width, int height) {
        if (width <= 0 || height <= 0) throw Error("", "", "the image size must be positive");
        if (!uploaded || uploaded_meshes != scene.meshes.size() || uploaded_textures != scene.textures.size())
            upload(scene);
        const RenderOptions& options = scene.render;
        stats = {};
        profiler.beginFrame();
        uniforms.beginFrame();
        cube_passes.bindEmptyVertexArray();
        GLint empty_vao = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &empty_vao);

        chooseEnvironments(scene);
        const GLuint sky = environment_cube ? environment_cube->radiance.id() : 0;
        if (options.reflections && options.probes) {
            DrawContext probe_ctx{scene, gpu, options, programs, uniforms, profiler, stats,
                                  Output::Linear, environments, sky, static_cast<GLuint>(empty_vao)};
            updateProbes(probe_ctx);
        }

        target.ensure(width, height, options.msaa);
        target.bind();
        {
            ScopedPass pass(profiler, "clear");
            gl::clearAll(scene.environment.color);
        }
        DrawContext ctx{scene, gpu, options, programs, uniforms, profiler, stats,
                        Output::Display, environments, sky, static_cast<GLuint>(empty_vao)};
        reflected_views.clear();
        const View camera = cameraView(scene.camera, width, height);
        drawView(ctx, camera);
        if (options.debug_view == DebugView::ReflectedFrusta) {
            ScopedPass pass(profiler, "debug_reflected_frusta");
            frusta_pass.run(ctx, camera, reflected_views);
        }
        // Over the finished view: the stencil still holds each pixel's deepest level (the
        // surface passes kept it), so each level can be coloured where it lies.
        if (options.debug_view == DebugView::StencilLevels && options.stencil) {
            ScopedPass pass(profiler, "debug_stencil_levels");
            runStencilLevelsPass(ctx, options.max_depth);
        }
    }

    void finishFrame() {
        stats.pass_times = profiler.endFrame();
        throwOnGlErrors("in the frame");
    }

    // Every object reflects the scene's environment, or its own probe once that has a picture.
    void chooseEnvironments(const Scene& scene) {
        EnvironmentSource scene_env;
        scene_env.uniform_radiance = environment_radiance;
        if (environment_cube) {
            scene_env.cube = environment_cube->prefiltered.id();
            scene_env.max_lod = environment_cube->maxLod();
        }
        environments.assign(scene.objects.size(), scene_env);
        probe_names.clear();
        for (const Object& o : scene.objects) probe_names.push_back(o.name);
        syncProbeStates(probes, scene);
        if (!scene.render.reflections || !scene.render.probes) return;
        for (const ProbeState& p : probes)
            if (p.valid) environments[static_cast<std::size_t>(p.object)] = probeSource(scene, p);
    }

    EnvironmentSource probeSource(const Scene& scene, const ProbeState& p) const {
        const Object& o = scene.objects.at(static_cast<std::size_t>(p.object));
        EnvironmentSource e;
        e.cube = p.cube.prefiltered.id();
        e.max_lod = p.cube.maxLod();
        e.probe_position = scene.worldCentre(o);
        // The box is in world space; a probe animated out of it would look up behind itself.
        e.box_projection = o.probe->box_projection &&
                           glm::all(glm::greaterThan(e.probe_position, o.probe->box.min)) &&
                           glm::all(glm::lessThan(e.probe_position, o.probe->box.max));
        e.box = o.probe->box;
        return e;
    }

    // Probes update in scene order; each sees the others' latest maps (this frame's for those
    // before it, the previous update's for those after it) and never its own object.
    void updateProbes(const DrawContext& ctx) {
        const Scene& scene = ctx.scene;
        for (ProbeState& p : probes) {
            const Object& o = scene.objects.at(static_cast<std::size_t>(p.object));
            const unsigned faces = facesToUpdate(p, o.probe->update);
            // Only the levels the object's materials sample are prefiltered; a level that
            // becomes needed later (a material edited in the viewer) is filled in then.
            const unsigned needed = levelsNeeded(o, p.cube.levels);
            const unsigned missing = needed & ~p.levels_ready;
            if (!faces && !missing) continue;
            if (faces) {
                ScopedPass pass(profiler, "probe_capture");
                runProbeCapture({ctx, p, *o.probe, scene.worldCentre(o), faces,
                                 environment_cube ? glm::vec3(0.0f) : environment_radiance,
                                 [&](const View& v) { drawView(ctx, v); }});
            }
            {
                ScopedPass pass(profiler, "probe_prefilter");
                if (faces) cube_passes.prefilter(p.cube, programs, /*samples=*/16, faces, needed);
                if (missing && faces != 0x3F) cube_passes.prefilter(p.cube, programs, 16, 0x3F & ~faces, missing);
            }
            // After a capture, levels not needed now are stale on the faces it rendered.
            p.levels_ready = faces ? needed : (p.levels_ready | missing);
            environments[static_cast<std::size_t>(p.object)] = probeSource(scene, p);
        }
    }

    // Everything seen in `view`: first each mirror's reflection, recursively (deepest level
    // first), then the view's own objects, which cover the mirrors where they stand in front,
    // then the sky where nothing was drawn.
    void drawView(const DrawContext& ctx, const View& view) {
        const Scene& scene = ctx.scene;
        const RenderOptions& options = ctx.options;
        std::vector<bool> surface_drawn(scene.objects.size(), false);
        // The stencil counts levels in 8 bits; the scene loader caps max_depth well below that.
        if (options.reflections && view.level < options.max_depth) {
            for (std::size_t i = 0; i < scene.objects.size(); ++i) {
                const Object& object = scene.objects[i];
                if (!object.mirror || static_cast<int>(i) == view.hidden_object) continue;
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
                if (options.debug_view == DebugView::ReflectedFrusta && ctx.output == Output::Display)
                    reflected_views.push_back(*reflected);

                const MirrorPassInput in{view, static_cast<int>(i), view.level, rect};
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
        const ScenePassInput in{view, view.level, surface_drawn};
        runScenePass(ctx, in);
        runSkyboxPass(ctx, in);
        stats.passes += 1;
    }

    void upload(const Scene& scene) {
        {
            gl::DebugGroup group(profiler.debugOutput(), "upload");
            uploadScene(scene);
        }
        throwOnGlErrors("in upload");
    }

    void uploadScene(const Scene& scene) {
        gpu.upload(scene);
        uploaded_meshes = scene.meshes.size();
        uploaded_textures = scene.textures.size();
        uploaded = true;
        // The environment: a uniform radiance, or a radiance cube map prefiltered once.
        environment_radiance = fromDisplay(scene.environment.color);
        environment_cube.reset();
        probes.clear();
        if (scene.environment.kind != EnvironmentKind::Color) {
            environment_cube = makeRadianceCube(environmentCubeSize(scene.environment));
            cube_passes.convert(scene.environment, *environment_cube, programs);
            cube_passes.prefilter(*environment_cube, programs, /*samples=*/64);
        }
    }
};

Renderer::Renderer() {
    // Without a current context GL answers nothing (glvnd's dispatch returns null).
    if (!glGetString(GL_VERSION))
        throw Error("", "", "no OpenGL context is current on this thread: create a speculum::HeadlessContext, or "
                            "make your window's OpenGL 4.5 core context current, before creating a Renderer");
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

std::vector<ProbeImages> Renderer::probeImages() {
    std::vector<ProbeImages> out;
    for (const ProbeState& p : impl_->probes) {
        if (!p.valid) continue;
        // The scene the probe belongs to is the last one rendered: its object names are needed.
        out.push_back({impl_->probe_names.at(static_cast<std::size_t>(p.object)),
                       impl_->cube_passes.readFaces(p.cube.radiance, p.resolution)});
    }
    return out;
}

void Renderer::setTimer(TimerKind kind) { impl_->profiler.setKind(kind); }

void Renderer::setGlDebug(bool enabled) { impl_->profiler.debugOutput().setEnabled(enabled); }

const FrameStats& Renderer::lastFrameStats() const { return impl_->stats; }

}  // namespace speculum
