// GLFW window and context; events to WindowEvents.
#include "viewer/window.hpp"

#include <cstring>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "speculum/error.hpp"

namespace speculum::viewer {

namespace {

// GLFW reports errors through a callback without a user pointer; keep the last one for the
// exception thrown when a call fails.
std::string& lastGlfwError() {
    static std::string message;
    return message;
}

void onGlfwError(int, const char* description) { lastGlfwError() = description ? description : "unknown error"; }

Key toKey(int key) {
    switch (key) {
        case GLFW_KEY_W: return Key::W;
        case GLFW_KEY_A: return Key::A;
        case GLFW_KEY_S: return Key::S;
        case GLFW_KEY_D: return Key::D;
        case GLFW_KEY_Q: return Key::Q;
        case GLFW_KEY_E: return Key::E;
        case GLFW_KEY_R: return Key::R;
        case GLFW_KEY_F: return Key::F;
        case GLFW_KEY_H: return Key::H;
        case GLFW_KEY_P: return Key::P;
        case GLFW_KEY_V: return Key::V;
        case GLFW_KEY_TAB: return Key::Tab;
        case GLFW_KEY_SPACE: return Key::Space;
        case GLFW_KEY_ESCAPE: return Key::Escape;
        case GLFW_KEY_LEFT_SHIFT:
        case GLFW_KEY_RIGHT_SHIFT: return Key::Shift;
        case GLFW_KEY_F1: return Key::F1;
        case GLFW_KEY_F5: return Key::F5;
        case GLFW_KEY_F12: return Key::F12;
        default: return Key::Unknown;
    }
}

}  // namespace

Window::Window(const std::string& title, int width, int height, bool vsync) {
    glfwSetErrorCallback(onGlfwError);
    const std::string hint =
        ". The viewer needs a display: set DISPLAY (or run it under xvfb-run); "
        "`speculum render` renders the same image headless, without one";
    if (!glfwInit()) throw Error("", "", "cannot open a window: " + lastGlfwError() + hint);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // The renderer draws into its own multisampled target and blits: the window needs none.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw Error("", "", "cannot create an OpenGL 4.5 core window: " + why + hint);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(vsync ? 1 : 0);
    glfwSetWindowUserPointer(window_, this);

    // Callbacks installed before ImGui's backend, which chains to them.
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        if (!self->events_) return;
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        const MouseButton b = button == GLFW_MOUSE_BUTTON_LEFT    ? MouseButton::Left
                              : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                                  : MouseButton::Middle;
        self->events_->onMouseButton(b, action == GLFW_PRESS, glm::vec2(x, y) * self->pixelScale());
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        if (self->events_) self->events_->onCursor(glm::vec2(x, y) * self->pixelScale());
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        if (self->events_) self->events_->onScroll(static_cast<float>(dy));
    });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        if (self->events_ && action != GLFW_REPEAT) self->events_->onKey(toKey(key), action == GLFW_PRESS);
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
        if (!self->events_) return;
        std::vector<std::string> files(paths, paths + count);
        self->events_->onDrop(files);
    });
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

glm::ivec2 Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
}

float Window::pixelScale() const {
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &fh);
    return w > 0 ? float(fw) / float(w) : 1.0f;
}

void Window::bindDefaultFramebuffer() {
    const glm::ivec2 size = framebufferSize();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.x, size.y);
}

Image Window::readBackBuffer() const {
    const glm::ivec2 size = framebufferSize();
    Image image{size.x, size.y, std::vector<std::uint8_t>(std::size_t(size.x) * size.y * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's row 0 is the bottom one; images start at the top. Opaque: the window has no alpha.
    const std::size_t row = std::size_t(size.x) * 4;
    std::vector<std::uint8_t> flipped(image.rgba.size());
    for (int y = 0; y < size.y; ++y)
        std::memcpy(flipped.data() + std::size_t(y) * row, image.rgba.data() + std::size_t(size.y - 1 - y) * row, row);
    for (std::size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
    image.rgba = std::move(flipped);
    return image;
}

}  // namespace speculum::viewer
