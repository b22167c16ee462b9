// The viewer's Dear ImGui panel: render switches, mirrors, objects, camera, frame times, files.
// Widgets read the scene and change it only through Session::set(), the path scripts use.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "speculum/renderer.hpp"
#include "viewer/session.hpp"

namespace speculum::viewer {

class Window;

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
    PanelRequests draw(Session& session, const std::string& renderer_name, const std::string& status, bool visible);

    bool time_passes = true;  // per-pass timing on (TimerKind::Wall or Gpu) or off

private:
    void drawRender(Session& session);
    void drawCamera(Session& session, PanelRequests& requests);
    void drawObjects(Session& session, PanelRequests& requests);
    void drawTiming(PanelRequests& requests);
    void drawFiles(Session& session, PanelRequests& requests);
    void edit(Session& session, const std::string& key, const nlohmann::json& value);

    std::deque<float> frame_ms_;
    FrameStats stats_;
    std::vector<std::pair<std::string, double>> pass_avg_;  // exponential average by name
    std::string edit_error_;
};

}  // namespace speculum::viewer
