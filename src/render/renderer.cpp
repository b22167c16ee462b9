// The renderer: each frame planned (render/frame_plan.hpp), then executed as a flat script of
// passes: probes first, then the camera, each view's objects before its mirrors (ViewOrder).
#include "speculum/renderer.hpp"

#include "render/cube_maps.hpp"
#include "render/debug_pass.hpp"
#include "render/display.hpp"
#include "render/draw_context.hpp"
#include "render/frame_plan.hpp"
#include "render/probe_pass.hpp"
#include "render/mirror_pass.hpp"
#include "render/reflection_texture.hpp"
#include "render/render_target.hpp"
#include "render/scene_pass.hpp"
#include "render/shadow_maps.hpp"
#include "render/ssr_pass.hpp"
#include "speculum/context.hpp"
#include "speculum/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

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
    ReflectedFrustaPass frusta_pass;
    // Texture mirrors' targets: the camera's, and the probes' (of other sizes, kept apart so
    // that neither reallocates the other's every frame).
    ReflectionTexturePool camera_reflections, probe_reflections;
    ShadowMaps shadow_maps;  // before the views, where changed; read by every view
    SsrPass ssr;             // the camera's screen-space reflections (render.ssr)
    std::size_t uploaded_meshes = 0, uploaded_textures = 0;
    bool uploaded = false;
    // How this frame's image reaches the display (see displayPath).
    enum class DisplayPath {
        Resolve,                 // every pass in radiance, then the display pass
        Direct,                  // every pass writes the displayed image
        DirectOverReflections,   // reflections in radiance; the camera's view and its mirrors' surfaces displayed
    };
    DisplayPath display_path = DisplayPath::Resolve;

    Impl() {
        gl::enableSeamlessCubeMaps();
        profiler.debugOutput().setEnabled(debugOutputWanted());
    }

    // Debug builds record GL errors by default; SPECULUM_GL_DEBUG=0 or 1 overrides.
    static bool debugOutputWanted() {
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
        if (!uploaded)
            throw Error("", "", "Renderer::upload(scene) must be called before the first frame");
        if (uploaded_meshes != scene.meshes.size() || uploaded_textures != scene.textures.size())
            throw Error("", "", "the scene has " + std::to_string(scene.meshes.size()) + " meshes and " +
                                    std::to_string(scene.textures.size()) + " textures, the last upload " +
                                    std::to_string(uploaded_meshes) + " and " + std::to_string(uploaded_textures) +
                                    ": call Renderer::upload(scene) after changing them");
        const RenderOptions& options = scene.render;
        stats = {};
        profiler.beginFrame();
        uniforms.beginFrame();
        const GLuint empty_vao = cube_passes.emptyVertexArray();

        // Probes captured once saw the old meshes: they capture again.
        if (gpu.ensureReflectionLod(scene, options.reflection_lod))
            for (ProbeState& p : probes) p.valid = false;
        chooseEnvironments(scene);
        programs.setLights(scene.lights);
        const GLuint sky = environment_cube ? environment_cube->radiance.id() : 0;
        {
            DrawContext shadow_ctx{scene, gpu, options, programs, uniforms, profiler, stats,
                                   Output::Image, environments, sky, empty_vao};
            std::optional<ScopedPass> pass;
            if (options.shadows) pass.emplace(profiler, "shadow_maps");
            // Surfaces read shadows only where a map was drawn: the lookups cost even when unused.
            programs.setShadows(shadow_maps.render(shadow_ctx));
        }
        if (options.reflections && options.probes) {
            DrawContext probe_ctx{scene, gpu, options, programs, uniforms, profiler, stats,
                                  Output::ProbeFace, environments, sky, empty_vao};
            updateProbes(probe_ctx);
        }

        DrawContext ctx{scene, gpu, options, programs, uniforms, profiler, stats,
                        Output::Image, environments, sky, empty_vao};
        const FramePlan plan = planCamera(scene, width, height);
        const bool ssr_on = screenSpaceReflectionsOn(options);
        target.ensure(width, height, options.msaa, /*ssr_gbuffer=*/ssr_on);
        display_path = target.canDrawDisplayed() ? displayPath(scene, plan, ssr_on) : DisplayPath::Resolve;
        ctx.output = display_path == DisplayPath::Direct ? Output::DisplayedImage : Output::Image;
        ctx.target = display_path == DisplayPath::Direct ? target.displayedDrawTarget() : target.drawTarget();
        if (ssr_on) target.clearSsrGbuffer();
        execute(ctx, plan);
        const View& camera = plan.nodes.front().view;
        // Over the camera's finished opaque image and its mirrors: the traced reflections replace
        // the probe's or environment's where they are confident (before any debug overlay).
        if (ssr_on)
            ssr.run(ctx, {target.framebuffer(), camera});
        else
            ssr.skip();
        if (options.debug_view == DebugView::ReflectedFrusta) {
            ScopedPass pass(profiler, "debug_reflected_frusta");
            std::vector<View> reflected_views;
            for (const PlanNode& node : plan.nodes)
                if (node.kind != NodeKind::Camera) reflected_views.push_back(node.view);
            frusta_pass.run(ctx, camera, reflected_views);
        }
        // Over the finished view: the stencil still holds each pixel's deepest level (the
        // surface passes kept it), so each level can be coloured where it lies.
        if (options.debug_view == DebugView::StencilLevels && options.stencil) {
            ScopedPass pass(profiler, "debug_stencil_levels");
            runStencilLevelsPass(ctx, options.max_depth);
        }
    }

    // Where the camera's passes can write the displayed image itself (the caller checks for one
    // sample: MSAA averages radiance): nothing blended over its opaque surfaces (BLEND parts,
    // debug overlays) and no SSR reading its radiance afterwards. With no reflection in view,
    // every pass does (Direct). With stencil mirrors only, drawn inside their stencil marks and
    // blended with their surfaces, the reflections are drawn in radiance and the camera's mirror
    // surfaces blend over them in their shader (DirectOverReflections). Texture mirrors, or
    // mirrors without stencil or blending, resolve as usual.
    static DisplayPath displayPath(const Scene& scene, const FramePlan& plan, bool ssr) {
        if (ssr || scene.render.debug_view != DebugView::None) return DisplayPath::Resolve;
        if (std::any_of(scene.objects.begin(), scene.objects.end(), hasBlendedParts)) return DisplayPath::Resolve;
        if (plan.nodes.size() == 1) return DisplayPath::Direct;
        if (!scene.render.stencil || !scene.render.blend) return DisplayPath::Resolve;
        for (const PlanNode& node : plan.nodes)
            if (node.kind != NodeKind::Camera && node.kind != NodeKind::StencilMirror) return DisplayPath::Resolve;
        return DisplayPath::DirectOverReflections;
    }

    // The samples averaged as radiance, then the display transform: the image's one tone map
    // (already applied where the frame drew the displayed image itself).
    void resolve() {
        if (display_path != DisplayPath::Resolve) return;
        ScopedPass pass(profiler, "resolve");
        target.resolve(programs.display(target.samples()), cube_passes.emptyVertexArray());
    }

    void finishFrame() {
        stats.pass_times = profiler.endFrame();
        throwOnGlErrors("in the frame");
    }

    // One frame, presented into `framebuffer` where given. A frame that fails trusts no shadow
    // map it may have drawn: the next draws them again.
    FrameStats guardedFrame(const Scene& scene, int width, int height, std::optional<unsigned> framebuffer) {
        try {
            frame(scene, width, height);
            resolve();
            if (framebuffer) {
                ScopedPass pass(profiler, "present");
                target.blitTo(*framebuffer);
            }
            finishFrame();
        } catch (...) {
            shadow_maps.forget();
            throw;
        }
        return stats;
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
        e.probe = true;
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
                const glm::vec3 clear = environment_cube ? glm::vec3(0.0f) : environment_radiance;
                // All six faces at once can be one layered pass; a single face (round robin)
                // is one pass either way.
                if (ctx.options.probe_mode == ProbeMode::Layered && faces == kAllCubeFaces)
                    runProbeCaptureLayered({ctx, p, *o.probe, scene.worldCentre(o), faces, clear});
                else
                    execute(ctx, planProbeFaces(scene, p.object, faces), &p, clear);
                p.valid = true;
            }
            {
                ScopedPass pass(profiler, "probe_prefilter");
                if (faces) cube_passes.prefilter(p.cube, programs, /*samples=*/16, faces, needed);
                if (missing && faces != kAllCubeFaces)
                    cube_passes.prefilter(p.cube, programs, 16, kAllCubeFaces & ~faces, missing, /*changed=*/0);
            }
            // After a capture, levels not needed now are stale on the faces it rendered.
            p.levels_ready = faces ? needed : (p.levels_ready | missing);
            environments[static_cast<std::size_t>(p.object)] = probeSource(scene, p);
        }
    }

    // The executor: one loop over the plan's steps, each a pass with its explicit input. Probe
    // faces draw into `probe`'s cube map, cleared to `clear`; the image into the render target;
    // texture mirrors into their reflection textures, cleared as their root is.
    void execute(const DrawContext& frame_ctx, const FramePlan& plan, ProbeState* probe = nullptr,
                 glm::vec3 clear = glm::vec3(0.0f)) {
        const Scene& scene = frame_ctx.scene;
        DrawContext ctx = frame_ctx;  // its target follows the node being drawn
        const int first_block = uniforms.writePlan(plan, scene, ctx.options);
        const glm::vec3 root_clear = probe ? clear : fromDisplay(scene.environment.color);
        ctx.background = root_clear;
        ReflectionTexturePool& pool = probe ? probe_reflections : camera_reflections;
        const int samples = probe ? 1 : ctx.options.msaa;
        std::vector<gl::TargetState> targets(plan.nodes.size());      // by node, for those that own one
        std::vector<const gl::Texture*> reflections(plan.nodes.size());  // texture mirrors, once resolved
        const auto node_at = [&](int index) -> const PlanNode& { return plan.nodes[static_cast<std::size_t>(index)]; };
        const auto mirror_input = [&](const PlanNode& node) {
            const PlanNode& parent = node_at(node.parent);
            return MirrorPassInput{parent.view, node.mirror, parent.stencil_level, node.rect, first_block + node.parent};
        };
        // A view's scene, sky and blend passes skip the same mirrors: found once per view, and
        // kept here for the whole plan since ScenePassInput refers to them.
        std::vector<std::optional<std::vector<bool>>> drawn_elsewhere(plan.nodes.size());
        const auto scene_input = [&](int index, bool ssr_gbuffer) {
            std::optional<std::vector<bool>>& drawn = drawn_elsewhere[static_cast<std::size_t>(index)];
            if (!drawn) drawn = plan.mirrorsDrawnBy(index, scene.objects.size());
            const PlanNode& view_node = node_at(index);
            return ScenePassInput{view_node.view, view_node.stencil_level, *drawn, first_block + index, ssr_gbuffer};
        };
        // DirectOverReflections: the camera's own view and the surfaces of the mirrors it sees
        // write the displayed image (sharing the depth-stencil buffer); all else radiance.
        const bool over_reflections = !probe && display_path == DisplayPath::DirectOverReflections;
        for (const PlanStep& step : plan.steps) {
            const PlanNode& node = node_at(step.node);
            ctx.target = targets[static_cast<std::size_t>(node.target_node)];
            ctx.output = frame_ctx.output;
            const bool view_step = step.op == PlanStep::Op::DrawView || step.op == PlanStep::Op::FinishView;
            if (over_reflections && ((view_step && node.view.level == 0) ||
                                     (step.op == PlanStep::Op::MirrorSurface && node.view.level == 1))) {
                ctx.output = Output::DisplayedImage;
                ctx.target = target.displayedDrawTarget();
                ctx.reflected_radiance = target.radianceTexture();
            }
            switch (step.op) {
                case PlanStep::Op::BeginTarget: {
                    gl::TargetState& node_target = targets[static_cast<std::size_t>(step.node)];
                    // Under a sky cube a root view's every pixel is drawn over, by a surface or
                    // by the sky wherever the depth stays at the far plane (runSkyboxPass; a
                    // root view has no scissor): its colour needs no clear. At 1280x720 with
                    // 4x MSAA that is 29 MB of half floats a frame that llvmpipe need not write.
                    const bool sky_covers = ctx.sky_cube != 0;
                    if (node.target.kind == PlanTarget::Kind::ProbeFace) {
                        node_target = bindProbeFace(
                            *probe, node.target.face, sky_covers ? std::nullopt : std::optional(clear),
                            scene.objects.at(static_cast<std::size_t>(node.target.probe_object)).name);
                    } else {
                        if (node.target.kind == PlanTarget::Kind::MirrorTexture) {
                            ReflectionTexture& texture = pool.get(node.target.texture);
                            texture.ensure(node.view.width, node.view.height, samples);
                            node_target = texture.drawTarget();
                        } else {
                            node_target = frame_ctx.target;
                        }
                        ScopedPass pass(profiler, "clear");
                        // Radiance that displays as exactly the colour given (tone mapped
                        // already where the passes write the displayed image).
                        if (sky_covers && node.kind == NodeKind::Camera) {
                            gl::clearDepthStencil(node_target);
                        } else if (over_reflections && node.kind == NodeKind::Camera) {
                            // The radiance is read only inside mirrors, whose stencil mark (or
                            // depth reset) writes the background there first: its colour needs
                            // no clear.
                            gl::clearDepthStencil(node_target);
                            gl::clearColor(target.displayedDrawTarget(), acesFit(root_clear));
                        } else {
                            gl::clearAll(node_target, ctx.output == Output::DisplayedImage ? acesFit(root_clear) : root_clear);
                        }
                    }
                    break;
                }
                case PlanStep::Op::MarkMirror: {
                    const MirrorPassInput in = mirror_input(node);
                    ScopedPass pass(profiler, "mirror_stencil");
                    runMirrorMark(ctx, in);
                    break;
                }
                case PlanStep::Op::ResetMirrorDepth: {
                    const MirrorPassInput in = mirror_input(node);
                    ScopedPass pass(profiler, "mirror_stencil");
                    runMirrorDepthReset(ctx, in, node.depth_reset_rect);
                    break;
                }
                case PlanStep::Op::DrawView: {
                    ScopedPass pass(profiler, node.view.level == 0 ? "scene" : "reflected_scene");
                    // Only the camera's own view writes SSR's inputs (its attachments 1 to 3).
                    const bool ssr_gbuffer = !probe && node.kind == NodeKind::Camera && target.hasSsrGbuffer();
                    const ScenePassInput in = scene_input(step.node, ssr_gbuffer);
                    if (ssr_gbuffer) target.setSsrGbufferWrites(true);
                    runScenePass(ctx, in);
                    if (ssr_gbuffer) target.setSsrGbufferWrites(false);
                    break;
                }
                case PlanStep::Op::FinishView: {
                    // After the view's mirrors: the sky only where nothing was drawn, the blended
                    // parts over the mirrors too.
                    ScopedPass pass(profiler, node.view.level == 0 ? "scene" : "reflected_scene");
                    const ScenePassInput in = scene_input(step.node, /*ssr_gbuffer=*/false);
                    runSkyboxPass(ctx, in);
                    runBlendPass(ctx, in);
                    break;
                }
                case PlanStep::Op::MirrorSurface: {
                    ScopedPass pass(profiler, "mirror_surface");
                    runMirrorSurface(ctx, mirror_input(node));
                    break;
                }
                case PlanStep::Op::ResolveReflection: {
                    const Object& object = scene.objects.at(static_cast<std::size_t>(node.mirror));
                    const View& parent = node_at(node.parent).view;
                    Plane plane = object.worldMirrorPlane();
                    if (plane.signedDistance(parent.virtual_eye) < 0.0f) plane.normal = -plane.normal;
                    reflections[static_cast<std::size_t>(step.node)] = &runReflectionResolve(
                        ctx, pool.get(node.target.texture), {node.view, parent, *object.mirror, plane});
                    break;
                }
                case PlanStep::Op::TextureSurface: {
                    ctx.target = targets[static_cast<std::size_t>(node_at(node.parent).target_node)];
                    const MirrorPassInput in = mirror_input(node);
                    const ReflectionTexture& texture = pool.get(node.target.texture);
                    ScopedPass pass(profiler, "mirror_surface");
                    runTextureMirrorSurface(ctx, {in, node.view, node.texture_rect,
                                                  *reflections[static_cast<std::size_t>(step.node)], texture.depth(),
                                                  texture.extent()});
                    break;
                }
            }
        }
        stats.mirrors_drawn += plan.reflectionCount();
        stats.passes += plan.passCount(scene);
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
    if (!gl::hasCurrentContext())
        throw Error("", "", "no OpenGL context is current on this thread: create a speculum::HeadlessContext, or "
                            "make your window's OpenGL 4.5 core context current, before creating a Renderer");
    const GLint major = gl::getInteger(GL_MAJOR_VERSION), minor = gl::getInteger(GL_MINOR_VERSION);
    if (major * 10 + minor < 45)
        throw Error("", "", "OpenGL 4.5 core is needed, the current context has " + currentGlVersion());
    impl_ = std::make_unique<Impl>();
}

Renderer::~Renderer() = default;

void Renderer::upload(const Scene& scene) { impl_->upload(scene); }

FrameStats Renderer::render(const Scene& scene, int width, int height) {
    return impl_->guardedFrame(scene, width, height, std::nullopt);
}

Image Renderer::readImage() { return impl_->target.readResolved(); }

Image Renderer::renderImage(const Scene& scene, int width, int height) {
    render(scene, width, height);
    return readImage();
}

FrameStats Renderer::renderToFramebuffer(const Scene& scene, unsigned framebuffer, int width, int height) {
    return impl_->guardedFrame(scene, width, height, framebuffer);
}

void Renderer::finish() { gl::finish(); }

std::vector<ProbeImages> Renderer::probeImages(const Scene& scene) {
    std::vector<ProbeImages> out;
    for (const ProbeState& p : impl_->probes) {
        if (!p.valid) continue;
        const auto index = static_cast<std::size_t>(p.object);
        if (index >= scene.objects.size() || !scene.objects[index].probe)
            throw Error("", "", "probeImages: the scene given is not the one last rendered (object " +
                                    std::to_string(p.object) + " has no probe in it)");
        out.push_back({scene.objects[index].name, impl_->cube_passes.readFaces(p.cube.radiance, p.resolution)});
    }
    return out;
}

std::vector<float> Renderer::ssrLookups() const { return impl_->ssr.lookups(); }

void Renderer::setTimer(TimerKind kind) { impl_->profiler.setKind(kind); }

void Renderer::setGlDebug(bool enabled) { impl_->profiler.debugOutput().setEnabled(enabled); }


}  // namespace speculum
