// The viewer's window: GLFW, an OpenGL 4.5 core context, and its events translated into the
// GLFW-free calls of WindowEvents. The only file of the viewer that includes GLFW.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "speculum/image.hpp"
#include "viewer/controls.hpp"

struct GLFWwindow;

namespace speculum::viewer {

class WindowEvents {
public:
    virtual ~WindowEvents() = default;
    virtual void onMouseButton(MouseButton button, bool down, glm::vec2 pixel) = 0;
    virtual void onCursor(glm::vec2 pixel) = 0;
    virtual void onScroll(float notches) = 0;
    virtual void onKey(Key key, bool down) = 0;
    virtual void onDrop(const std::vector<std::string>& paths) = 0;
};

class Window {
public:
    // Opens the window and makes its context current. Throws speculum::Error saying what is
    // missing (no display, no OpenGL 4.5 core) and that `speculum render` needs neither.
    Window(const std::string& title, int width, int height, bool vsync);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void setEvents(WindowEvents* events) { events_ = events; }
    bool shouldClose() const;
    void requestClose();
    void pollEvents();
    void swapBuffers();
    // In pixels (what GL renders), which differs from the window size on HiDPI screens.
    glm::ivec2 framebufferSize() const;
    // Window coordinates (events) to framebuffer pixels.
    float pixelScale() const;
    void setTitle(const std::string& title);

    // Binds the default framebuffer for drawing over the 3D view (the UI).
    void bindDefaultFramebuffer();
    // The back buffer as drawn so far this frame (call before swapBuffers), row 0 at the top.
    Image readBackBuffer() const;

    GLFWwindow* handle() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
    WindowEvents* events_ = nullptr;
};

}  // namespace speculum::viewer
