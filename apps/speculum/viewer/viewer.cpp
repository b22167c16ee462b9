// The viewer's loop and the event script runner.
#include "viewer/viewer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string_view>

#include "speculum/speculum.hpp"
#include "viewer/controls.hpp"
#include "viewer/panel.hpp"
#include "viewer/script.hpp"
#include "viewer/session.hpp"
#include "viewer/settings.hpp"
#include "viewer/window.hpp"

namespace speculum::viewer {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class Viewer final : public ControlActions, public WindowEvents {
public:
    explicit Viewer(const ViewOptions& options)
        : session_(options.scene_file, options.overrides, options.model),  // the scene loads before a window opens
          window_("speculum view — " + (options.scene_file.empty() ? std::string("default scene") : options.scene_file),
                  options.width, options.height, options.vsync && options.script.empty() && options.screenshot.empty()),
          renderer_(std::make_unique<Renderer>()),
          panel_(std::make_unique<Panel>(window_)),
          controls_(session_.camera(), *this),
          renderer_name_(currentRendererName()),
          software_(currentRendererIsSoftware()) {
        window_.setEvents(this);
        applyTimer();
        if (!options.script.empty()) {
            script_source_ = options.script;
            script_ = loadScript(options.script);
        }
        if (!options.screenshot.empty()) {
            if (script_source_.empty()) script_source_ = "--screenshot";
            const int line = script_.empty() ? 0 : script_.back().line;
            script_.push_back({"frames", {std::to_string(options.frames)}, line + 1});
            script_.push_back({"screenshot", {options.screenshot}, line + 1});
        }
        scripted_ = !script_source_.empty();
        // Scripted runs and screenshots are deterministic: their scene time stays where the
        // script's `time` lines put it (0 until the first).
        if (scripted_) session_.setPlaying(false);
        panel_->scripted_time = scripted_;
        std::fprintf(stdout, "speculum view: %s on %s\n",
                     options.scene_file.empty() ? "default scene" : options.scene_file.c_str(), renderer_name_.c_str());
        std::fflush(stdout);
    }

    ~Viewer() override {
        window_.setEvents(nullptr);
        debug_images_ = {};  // the panel's textures, ImGui's GL objects, then the renderers', while the
        panel_.reset();      // context lives
        compare_renderer_.reset();
        renderer_.reset();
    }

    int run() {
        auto last = Clock::now();
        while (!window_.shouldClose() && !quit_) {
            const auto start = Clock::now();
            window_.pollEvents();
            // Scripted runs advance a fixed 1/60 s a frame, so that they do not depend on speed.
            const float dt = scripted_ ? 1.0f / 60.0f : std::chrono::duration<float>(start - last).count();
            last = start;
            if (scripted_ && !stepScript()) break;
            controls_.update(dt);
            // Wall-clock time while playing; a stall (a reload, a moved window) jumps 0.25 s at most.
            if (!scripted_) session_.advance(std::min(dt, 0.25f));
            session_.pollFiles(start);
            uploadIfNeeded();

            const glm::ivec2 fb = window_.framebufferSize();
            if (fb.x <= 0 || fb.y <= 0) continue;  // minimised
            const FrameStats stats = renderer_->renderToFramebuffer(session_.scene(), 0, fb.x, fb.y);
            debug_clock_ += dt;
            refreshDebugImages(fb);
            window_.bindDefaultFramebuffer();
            const PanelRequests requests = panel_->draw(session_, renderer_name_, status_, show_ui_, debug_images_);
            if (!window_screenshot_.empty()) {
                writeImage(window_.readBackBuffer(), window_screenshot_);
                report("wrote " + window_screenshot_ + " (window with the panel)");
                window_screenshot_.clear();
            }
            window_.swapBuffers();
            handle(requests);
            panel_->recordFrame(std::chrono::duration<double, std::milli>(Clock::now() - start).count(), stats);
            ++frame_;
        }
        return 0;
    }

    // ControlActions.
    void frameSelected() override { session_.frameSelected(); }
    void pick(glm::vec2 pixel) override {
        const glm::ivec2 fb = window_.framebufferSize();
        session_.pick(pixel, fb.x, fb.y);
    }
    void toggleUi() override { show_ui_ = !show_ui_; }
    void screenshot() override {
        std::string path;
        for (int n = 1; path.empty() || fs::exists(path); ++n) {
            char name[64];
            std::snprintf(name, sizeof name, "speculum-view-%03d.png", n);
            path = name;
        }
        writeViewScreenshot(path);
    }
    void reload() override { session_.reload(); }
    void togglePlay() override {
        if (scripted_) return report("scripted run: scene time moves only by the script's time command");
        session_.setPlaying(!session_.playing());
    }
    void quit() override { quit_ = true; }

    // WindowEvents: what the panel does not take goes to the controls. Releases always do, so
    // that a drag ending over the panel ends.
    void onMouseButton(MouseButton button, bool down, glm::vec2 pixel) override {
        if (down && panel_->wantsMouse()) return;
        controls_.mouseButton(button, down, pixel);
    }
    void onCursor(glm::vec2 pixel) override { controls_.cursorMoved(pixel, float(window_.framebufferSize().y)); }
    void onScroll(float notches) override {
        if (!panel_->wantsMouse()) controls_.scroll(notches);
    }
    void onKey(Key key, bool down) override {
        if (down && panel_->wantsKeyboard()) return;
        controls_.key(key, down);
    }
    void onDrop(const std::vector<std::string>& paths) override {
        for (const std::string& path : paths) {
            try {
                session_.addModel(path);
            } catch (const Error& e) {
                report(std::string("cannot add the dropped file: ") + e.what());
            }
        }
    }

private:
    void applyTimer() {
        renderer_->setTimer(!panel_->time_passes ? TimerKind::None : software_ ? TimerKind::Wall : TimerKind::Gpu);
    }

    void uploadIfNeeded() {
        if (!session_.takeUploadRequest()) return;
        renderer_->upload(session_.scene());
        compare_needs_upload_ = true;
    }

    // The debug windows' pictures, at most every kDebugRefreshS (reading back is slow on
    // software renderers): each probe's cube map unfolded, and the view with the clip plane on
    // and off rendered at half size by a second renderer (its own target and probes, so the
    // main view's target is not resized twice a frame).
    static constexpr double kDebugRefreshS = 0.25;
    void refreshDebugImages(glm::ivec2 fb) {
        if (panel_->show_probe_maps && due(last_probe_refresh_)) {
            debug_images_.probes.resize(0);
            for (ProbeImages& p : renderer_->probeImages(session_.scene())) {
                DebugImages::Probe shown;
                shown.object = p.object;
                shown.resolution = p.faces[0].width;
                shown.cross.upload(cubeCross(p.faces.data()));
                debug_images_.probes.push_back(std::move(shown));
            }
        }
        if (panel_->show_clip_compare && due(last_clip_refresh_)) {
            if (!compare_renderer_) {
                compare_renderer_ = std::make_unique<Renderer>();
                compare_needs_upload_ = true;
            }
            Scene copy = session_.scene();
            copy.render.debug_view = DebugView::None;  // the comparison is about the clip plane alone
            if (std::exchange(compare_needs_upload_, false)) compare_renderer_->upload(copy);
            const int w = std::max(1, fb.x / 2), h = std::max(1, fb.y / 2);
            copy.render.clip_plane = true;
            debug_images_.clip_on.upload(compare_renderer_->renderImage(copy, w, h));
            copy.render.clip_plane = false;
            debug_images_.clip_off.upload(compare_renderer_->renderImage(copy, w, h));
        }
        if (!panel_->show_clip_compare && compare_renderer_) {
            compare_renderer_.reset();  // its GPU copy of the scene goes when the window closes
            debug_images_.clip_on = {};
            debug_images_.clip_off = {};
            last_clip_refresh_.reset();
        }
        if (!panel_->show_probe_maps) last_probe_refresh_.reset();
    }
    bool due(std::optional<double>& last) {
        if (last && debug_clock_ - *last < kDebugRefreshS) return false;
        last = debug_clock_;
        return true;
    }

    void handle(const PanelRequests& r) {
        if (r.screenshot) screenshot();
        if (r.reload) session_.reload();
        if (r.reset_camera) session_.camera().reset();
        if (r.frame_selected) session_.frameSelected();
        if (r.timer_changed) applyTimer();
    }

    void report(const std::string& message) {
        status_ = message;
        std::fprintf(stdout, "speculum view: %s\n", message.c_str());
        std::fflush(stdout);
    }

    // The 3D view alone, as `speculum render` would write it: render() into the renderer's own
    // target, read back resolved.
    void writeViewScreenshot(const std::string& path) {
        uploadIfNeeded();
        const glm::ivec2 fb = window_.framebufferSize();
        renderer_->render(session_.scene(), fb.x, fb.y);
        writeImage(renderer_->readImage(), path);
        report("wrote " + path + " (" + std::to_string(fb.x) + "x" + std::to_string(fb.y) + ", 3D view)");
    }

    // Script: runs commands until one waits for frames. False when the script has ended.
    bool stepScript();
    bool runCommand(const ScriptCommand& c);  // true: continue with the next line this frame

    // One handler per script command (script.hpp lists them); each returns as runCommand does.
    using CommandHandler = bool (Viewer::*)(const ScriptCommand&);
    struct CommandEntry {
        std::string_view name;
        CommandHandler run;
    };
    static const CommandEntry kCommands[];
    static constexpr bool handlesEveryScriptCommand();

    bool runFrames(const ScriptCommand& c);
    bool runDrag(const ScriptCommand& c);  // orbit, look, pan
    bool runZoom(const ScriptCommand& c);
    bool runKey(const ScriptCommand& c);  // key, hold
    bool runClick(const ScriptCommand& c);
    bool runSelect(const ScriptCommand& c);
    bool runSet(const ScriptCommand& c);
    bool runDebug(const ScriptCommand& c);
    bool runTime(const ScriptCommand& c);
    bool runDrop(const ScriptCommand& c);
    bool runScreenshot(const ScriptCommand& c);
    bool runWindowScreenshot(const ScriptCommand& c);
    bool runCameraJson(const ScriptCommand& c);
    bool runTouch(const ScriptCommand& c);
    bool runSignal(const ScriptCommand& c);
    bool runWaitReload(const ScriptCommand& c);
    bool runExpectError(const ScriptCommand& c);
    bool runExpectOk(const ScriptCommand& c);
    bool runEcho(const ScriptCommand& c);
    bool runQuit(const ScriptCommand& c);
    float numberArg(const ScriptCommand& c, std::size_t i) const { return scriptFloat(c, i, script_source_); }
    [[noreturn]] void scriptFail(const ScriptCommand& c, const std::string& reason) const {
        throw Error(script_source_, "line " + std::to_string(c.line), c.name + ": " + reason);
    }
    glm::vec2 viewCentre() const { return glm::vec2(window_.framebufferSize()) * 0.5f; }

    Session session_;
    Window window_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Panel> panel_;
    Controls controls_;
    std::string renderer_name_;
    bool software_ = false;
    bool show_ui_ = true;
    bool quit_ = false;
    std::string status_;
    std::string window_screenshot_;  // written after this frame's panel
    long long frame_ = 0;

    // Debug windows.
    DebugImages debug_images_;
    std::unique_ptr<Renderer> compare_renderer_;  // clip plane on/off, while that window is open
    bool compare_needs_upload_ = true;
    double debug_clock_ = 0.0;  // seconds of frames (scripted: 1/60 s a frame)
    std::optional<double> last_probe_refresh_, last_clip_refresh_;

    // Script state.
    std::string script_source_;
    std::vector<ScriptCommand> script_;
    bool scripted_ = false;
    std::size_t next_ = 0;
    int wait_frames_ = 0;
    std::optional<Key> held_key_;
    std::optional<Clock::time_point> reload_deadline_;
    int reload_baseline_ = 0;
};

bool Viewer::stepScript() {
    if (wait_frames_ > 0) {
        if (--wait_frames_ > 0) return true;
        if (held_key_) controls_.key(*std::exchange(held_key_, std::nullopt), /* down= */ false);
    }
    if (reload_deadline_) {
        if (session_.reloadAttempts() > reload_baseline_) {
            reload_deadline_.reset();
        } else {
            if (Clock::now() > *reload_deadline_) scriptFail(script_[next_ - 1], "no reload happened in time");
            return true;
        }
    }
    while (next_ < script_.size()) {
        const ScriptCommand& c = script_[next_++];
        if (!runCommand(c)) return !quit_;
    }
    return false;
}

constexpr Viewer::CommandEntry Viewer::kCommands[] = {
    {"frames", &Viewer::runFrames},
    {"orbit", &Viewer::runDrag},
    {"pan", &Viewer::runDrag},
    {"look", &Viewer::runDrag},
    {"zoom", &Viewer::runZoom},
    {"key", &Viewer::runKey},
    {"hold", &Viewer::runKey},
    {"click", &Viewer::runClick},
    {"select", &Viewer::runSelect},
    {"set", &Viewer::runSet},
    {"drop", &Viewer::runDrop},
    {"screenshot", &Viewer::runScreenshot},
    {"window-screenshot", &Viewer::runWindowScreenshot},
    {"camera-json", &Viewer::runCameraJson},
    {"touch", &Viewer::runTouch},
    {"signal", &Viewer::runSignal},
    {"wait-reload", &Viewer::runWaitReload},
    {"expect-error", &Viewer::runExpectError},
    {"expect-ok", &Viewer::runExpectOk},
    {"echo", &Viewer::runEcho},
    {"quit", &Viewer::runQuit},
    {"debug", &Viewer::runDebug},
    {"time", &Viewer::runTime},
};

// The parser's table (kScriptCommands) and this one name the same commands, each once.
constexpr bool Viewer::handlesEveryScriptCommand() {
    if (std::size(kCommands) != std::size(kScriptCommands)) return false;
    for (const ScriptCommandSpec& spec : kScriptCommands)
        if (std::count_if(std::begin(kCommands), std::end(kCommands),
                          [&](const CommandEntry& e) { return e.name == spec.name; }) != 1)
            return false;
    return true;
}

bool Viewer::runCommand(const ScriptCommand& c) {
    static_assert(handlesEveryScriptCommand(), "every command script.hpp parses needs one handler here");
    for (const CommandEntry& entry : kCommands)
        if (entry.name == c.name) return (this->*entry.run)(c);
    scriptFail(c, "not implemented");
}

bool Viewer::runFrames(const ScriptCommand& c) {
    wait_frames_ = scriptInt(c, 0, script_source_);
    return wait_frames_ == 0;
}

bool Viewer::runDrag(const ScriptCommand& c) {
    // A drag from the view's centre, through the same controls as the mouse.
    const MouseButton button = c.name == "pan" ? MouseButton::Right : MouseButton::Left;
    const glm::vec2 from = viewCentre(), to = from + glm::vec2(numberArg(c, 0), numberArg(c, 1));
    controls_.mouseButton(button, true, from);
    controls_.cursorMoved(to, float(window_.framebufferSize().y));
    controls_.mouseButton(button, false, to);
    return true;
}

bool Viewer::runZoom(const ScriptCommand& c) {
    controls_.scroll(numberArg(c, 0));
    return true;
}

bool Viewer::runKey(const ScriptCommand& c) {
    const Key key = keyFromName(c.args[0]);
    if (key == Key::Unknown) scriptFail(c, "unknown key \"" + c.args[0] + "\"");
    controls_.key(key, true);
    if (c.name == "key") {
        controls_.key(key, false);
        return true;
    }
    held_key_ = key;  // "hold": released when its frames have passed
    wait_frames_ = scriptInt(c, 1, script_source_);
    return wait_frames_ == 0;
}

bool Viewer::runClick(const ScriptCommand& c) {
    const glm::vec2 at(numberArg(c, 0), numberArg(c, 1));
    controls_.mouseButton(MouseButton::Left, true, at);
    controls_.mouseButton(MouseButton::Left, false, at);
    return true;
}

bool Viewer::runSelect(const ScriptCommand& c) {
    try {
        session_.select(c.args[0]);
    } catch (const Error& e) {
        scriptFail(c, e.what());
    }
    return true;
}

bool Viewer::runSet(const ScriptCommand& c) {
    // "set KEY VALUE" or "set KEY=VALUE"; VALUE is JSON, or a bare word taken as a string.
    const std::string& text = c.args.empty() ? std::string() : c.args[0];
    const std::size_t split = text.find_first_of(" \t=");
    if (split == std::string::npos) scriptFail(c, "expected KEY VALUE");
    const std::string key = text.substr(0, split);
    const std::string raw = text.substr(text.find_first_not_of(" \t=", split));
    nlohmann::json value = nlohmann::json::parse(raw, nullptr, /* allow_exceptions= */ false);
    if (value.is_discarded()) value = raw;
    try {
        session_.set(key, value);
    } catch (const Error& e) {
        scriptFail(c, e.what());
    }
    return true;
}

bool Viewer::runDebug(const ScriptCommand& c) {
    // "debug probe_maps|clip_plane|<a render.debug_view name> on|off": as the panel's Debug
    // section. A render view turned on replaces the one on; turned off, it leaves "none".
    const std::string& view = c.args[0];
    const std::string& state = c.args[1];
    if (state != "on" && state != "off") scriptFail(c, "expected on or off, got \"" + state + "\"");
    const bool on = state == "on";
    if (view == "probe_maps") {
        panel_->show_probe_maps = on;
        return true;
    }
    if (view == "clip_plane") {
        panel_->show_clip_compare = on;
        return true;
    }
    std::string names = "probe_maps, clip_plane";
    for (const auto& v : schema::enumSchema(DebugView{}).names) {
        if (v.value == DebugView::None) continue;
        names += ", " + std::string(v.name);
        if (v.name != view) continue;
        if (on) session_.set("render.debug_view", std::string(v.name));
        else if (session_.scene().render.debug_view == v.value) session_.set("render.debug_view", "none");
        return true;
    }
    scriptFail(c, "unknown debug view \"" + view + "\" (" + names + ")");
}

bool Viewer::runTime(const ScriptCommand& c) {
    // "time SECONDS": the scene posed at that time, paused (as the panel's slider).
    session_.setPlaying(false);
    try {
        session_.setTime(numberArg(c, 0));
    } catch (const Error& e) {
        scriptFail(c, e.what());
    }
    return true;
}

bool Viewer::runDrop(const ScriptCommand& c) {
    // A window reports a failed drop and goes on; a script that drops a bad file fails.
    try {
        session_.addModel(c.args[0]);
    } catch (const Error& e) {
        scriptFail(c, std::string("cannot add the dropped file: ") + e.what());
    }
    return true;
}

bool Viewer::runScreenshot(const ScriptCommand& c) {
    writeViewScreenshot(c.args[0]);
    return true;
}

bool Viewer::runWindowScreenshot(const ScriptCommand& c) {
    window_screenshot_ = c.args[0];  // after this frame's panel; the next line waits for it
    wait_frames_ = 1;
    return false;
}

bool Viewer::runCameraJson(const ScriptCommand& c) {
    std::ofstream out(c.args[0]);
    out << "{" << cameraJson(session_.camera().camera()) << "}\n";
    if (!out) scriptFail(c, "cannot write " + c.args[0]);
    return true;
}

bool Viewer::runTouch(const ScriptCommand& c) {
    std::error_code ec;
    fs::last_write_time(c.args[0], fs::file_time_type::clock::now(), ec);
    if (ec) scriptFail(c, "cannot touch " + c.args[0] + ": " + ec.message());
    return true;
}

bool Viewer::runSignal(const ScriptCommand& c) {
    std::ofstream out(c.args[0]);
    if (!out) scriptFail(c, "cannot write " + c.args[0]);
    return true;
}

bool Viewer::runWaitReload(const ScriptCommand& c) {
    const float seconds = c.args.empty() ? 30.0f : numberArg(c, 0);
    reload_baseline_ = session_.reloadAttempts();
    reload_deadline_ = Clock::now() + std::chrono::milliseconds(int(seconds * 1000.0f));
    return false;
}

bool Viewer::runExpectError(const ScriptCommand& c) {
    if (session_.loadError().empty()) scriptFail(c, "the scene loaded without an error");
    if (!c.args.empty() && session_.loadError().find(c.args[0]) == std::string::npos)
        scriptFail(c, "the error does not mention \"" + c.args[0] + "\": " + session_.loadError());
    std::fprintf(stdout, "speculum view: expected error shown: %s\n", session_.loadError().c_str());
    return true;
}

bool Viewer::runExpectOk(const ScriptCommand& c) {
    if (!session_.loadError().empty()) scriptFail(c, "the scene failed to load: " + session_.loadError());
    return true;
}

bool Viewer::runEcho(const ScriptCommand& c) {
    std::fprintf(stdout, "%s\n", c.args.empty() ? "" : c.args[0].c_str());
    std::fflush(stdout);
    return true;
}

bool Viewer::runQuit(const ScriptCommand&) {
    quit_ = true;
    return false;
}

}  // namespace

int runViewer(const ViewOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace speculum::viewer
