// Mouse and keyboard to camera and viewer actions.
#include "viewer/controls.hpp"

#include <map>

namespace speculum::viewer {

Key keyFromName(const std::string& name) {
    static const std::map<std::string, Key> names = {
        {"w", Key::W},     {"a", Key::A},         {"s", Key::S},           {"d", Key::D},   {"q", Key::Q},
        {"e", Key::E},     {"r", Key::R},         {"f", Key::F},           {"h", Key::H},   {"p", Key::P},
        {"v", Key::V},     {"tab", Key::Tab},     {"space", Key::Space},     {"escape", Key::Escape}, {"shift", Key::Shift},
        {"f1", Key::F1},   {"f5", Key::F5},       {"f12", Key::F12}};
    const auto it = names.find(name);
    return it == names.end() ? Key::Unknown : it->second;
}

void Controls::mouseButton(MouseButton button, bool down, glm::vec2 pixel) {
    if (button == MouseButton::Left) {
        if (down) {
            press_ = pixel;
            travel_ = 0.0f;
        } else if (left_ && travel_ < 3.0f) {
            actions_.pick(press_);
        }
        left_ = down;
    } else {
        right_ = down;
    }
    last_ = pixel;
}

void Controls::cursorMoved(glm::vec2 pixel, float viewport_height) {
    const glm::vec2 d = pixel - last_;
    last_ = pixel;
    if (left_) {
        travel_ += glm::length(d);
        if (camera_.flyMode()) camera_.look(d.x, d.y);
        else camera_.orbit(d.x, d.y);
    } else if (right_) {
        camera_.pan(d.x, d.y, viewport_height);
    }
}

void Controls::scroll(float notches) { camera_.zoom(notches); }

void Controls::key(Key key, bool down) {
    switch (key) {
        case Key::W: w_ = down; return;
        case Key::A: a_ = down; return;
        case Key::S: s_ = down; return;
        case Key::D: d_ = down; return;
        case Key::Q: q_ = down; return;
        case Key::E: e_ = down; return;
        case Key::Shift: shift_ = down; return;
        default: break;
    }
    if (!down) return;
    switch (key) {
        case Key::Tab:
        case Key::V: camera_.setFlyMode(!camera_.flyMode()); break;
        case Key::R: camera_.reset(); break;
        case Key::F: actions_.frameSelected(); break;
        case Key::H:
        case Key::F1: actions_.toggleUi(); break;
        case Key::P:
        case Key::F12: actions_.screenshot(); break;
        case Key::F5: actions_.reload(); break;
        case Key::Space: actions_.togglePlay(); break;
        case Key::Escape: actions_.quit(); break;
        default: break;
    }
}

void Controls::update(float seconds) {
    if (!camera_.flyMode()) return;
    FlyInput in;
    in.forward = int(w_) - int(s_);
    in.right = int(d_) - int(a_);
    in.up = int(e_) - int(q_);
    in.fast = shift_;
    camera_.fly(in, seconds);
}

}  // namespace speculum::viewer
