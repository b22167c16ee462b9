// The viewer's Dear ImGui panel: render switches, mirrors, probes, objects, camera, frame times,
// scene time, files, and the debug windows (probe cube maps, clip plane on/off). Widgets read the scene and
// change it only through Session::set(), the path scripts use.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "speculum/renderer.hpp"
#include "viewer/session.hpp"

namespace speculum::viewer {

class Window;

// An RGBA8 image in a GL texture for ImGui to draw. Move-only: created with DSA on the first
// upload, deleted with the holder (the viewer's one GL object outside libspeculum).
class PanelTexture {
public:
    PanelTexture() = default;
    ~PanelTexture();
    PanelTexture(PanelTexture&& other) noexcept;
    PanelTexture& operator=(PanelTexture&& other) noexcept;
    PanelTexture(const PanelTexture&) = delete;
    PanelTexture& operator=(const PanelTexture&) = delete;

    // Copies `image` in, reallocating when its size changed.
    void upload(const Image& image);
    unsigned id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return id_ == 0; }

private:
    unsigned id_ = 0;
    int width_ = 0, height_ = 0;
};

// What the debug windows show, refreshed by the loop (which owns the renderers) a few times a
// second while a window is open.
struct DebugImages {
    struct Probe {
        std::string object;
        int resolution = 0;
        PanelTexture cross;  // the six faces as cubeCross() lays them out
    };
    std::vector<Probe> probes;
    PanelTexture clip_on, clip_off;  // the 3D view with the clip plane on and off
};

// What the panel asks of the loop this frame.
struct PanelRequests {
    bool screenshot = false;
    bool reload = false;
    bool reset_camera = false;
    bool frame_selected = false;
    bool timer_changed = false;
};

class Panel {
public:
    // Creates the ImGui context and its GLFW and OpenGL 3 backends for `window`.
    explicit Panel(Window& window);
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    // Whether ImGui takes the mouse or the keyboard (the cursor is over the panel, a field has
    // focus): the 3D view's controls then ignore the event.
    bool wantsMouse() const;
    bool wantsKeyboard() const;

    // One sample of the frame-time plot and the frame's counts.
    void recordFrame(double frame_ms, const FrameStats& stats);

    // Builds and draws the panel into the bound framebuffer. `status` is a line shown at the
    // bottom (the last screenshot written, a bad drop).
    PanelRequests draw(Session& session, const std::string& renderer_name, const std::string& status, bool visible,
                       const DebugImages& debug);

    bool time_passes = true;  // per-pass timing on (TimerKind::Wall or Gpu) or off
    bool scripted_time = false;  // a scripted run: scene time moves only by the script's `time`
    // Debug windows (the loop refreshes DebugImages only for those open).
    bool show_probe_maps = false;
    bool show_clip_compare = false;

private:
    void drawRender(Session& session);
    void drawCamera(Session& session, PanelRequests& requests);
    void drawObjects(Session& session, PanelRequests& requests, bool scroll_to_selection);
    void drawTiming(PanelRequests& requests);
    void drawTime(Session& session);
    void drawFiles(Session& session, PanelRequests& requests);
    void drawDebug(Session& session);
    void drawDebugWindows(const DebugImages& debug);
    void drawProbe(Session& session, const Object& object, const std::string& prefix);
    void edit(Session& session, const std::string& key, const nlohmann::json& value);

    std::deque<float> frame_ms_;
    FrameStats stats_;
    std::vector<std::pair<std::string, double>> pass_avg_;  // exponential average by name
    std::string edit_error_;
    int selection_seen_ = -1;  // the selection at the last frame, to scroll to a new one
};

}  // namespace speculum::viewer
