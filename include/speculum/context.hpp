// An OpenGL 4.5 core context without a display, through EGL: Mesa's surfaceless platform
// (llvmpipe without a GPU), or an EGL device on a GPU driver.
#pragma once

#include <memory>
#include <string>

namespace speculum {

class HeadlessContext {
public:
    // Creates the context and makes it current on this thread. Throws speculum::Error saying
    // what is missing when no EGL driver gives OpenGL 4.5 core.
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(HeadlessContext&&) noexcept;
    HeadlessContext& operator=(HeadlessContext&&) noexcept;

    void makeCurrent();
    // "Mesa ... llvmpipe (LLVM 15.0.6, 256 bits)", "NVIDIA H100 ...".
    std::string renderer() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The GL_RENDERER and GL_VERSION strings of the current context.
std::string currentRendererName();
std::string currentGlVersion();
// True for software rasterisers (llvmpipe, softpipe, swrast), whose timer queries measure only
// command submission.
bool currentRendererIsSoftware();

}  // namespace speculum
