// The viewer's controls: mouse and keyboard events, from GLFW's callbacks or from an event
// script, turned into camera moves and viewer actions. No GL and no GLFW: the window translates
// its events into these calls, and so does the script runner.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "viewer/camera_controller.hpp"

namespace speculum::viewer {

enum class MouseButton { Left, Right, Middle };

enum class Key { Unknown, W, A, S, D, Q, E, R, F, H, P, V, Tab, Space, Escape, Shift, F1, F5, F12 };

// "w", "tab", "space", "escape", "shift", "f1", ...; Key::Unknown for anything else.
Key keyFromName(const std::string& name);

// What the controls ask of the viewer beyond moving the camera.
class ControlActions {
public:
    virtual ~ControlActions() = default;
    virtual void frameSelected() = 0;
    virtual void pick(glm::vec2 pixel) = 0;  // a click without a drag
    virtual void toggleUi() = 0;
    virtual void screenshot() = 0;
    virtual void reload() = 0;
    virtual void togglePlay() = 0;  // scene time: play/pause
    virtual void quit() = 0;
};

//   left drag: orbit (fly mode: look)      right or middle drag: pan      wheel: zoom
//   Tab or V: fly mode on/off   W A S D: move   Q E: down, up   Shift: faster (fly mode)
//   R: back to the scene's camera   F: frame the selected object   click: select
//   H or F1: hide the panel   P or F12: screenshot   F5: reload   Space: play/pause   Escape: quit
class Controls {
public:
    Controls(CameraController& camera, ControlActions& actions) : camera_(camera), actions_(actions) {}

    void mouseButton(MouseButton button, bool down, glm::vec2 pixel);
    // `viewport_height` converts pan drags into metres.
    void cursorMoved(glm::vec2 pixel, float viewport_height);
    void scroll(float notches);
    void key(Key key, bool down);
    // Moves the camera for the fly keys held during `seconds`.
    void update(float seconds);

    bool dragging() const { return left_ || right_; }

private:
    CameraController& camera_;
    ControlActions& actions_;
    bool left_ = false, right_ = false;
    glm::vec2 last_{0.0f}, press_{0.0f};
    float travel_ = 0.0f;  // pixels moved since the left button went down
    bool w_ = false, a_ = false, s_ = false, d_ = false, q_ = false, e_ = false, shift_ = false;
};

}  // namespace speculum::viewer
