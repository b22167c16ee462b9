// Headless OpenGL 4.5 core through EGL. Display choice, in order: a hardware EGL device
// (EGL_EXT_platform_device, for GPU drivers), Mesa's surfaceless platform (llvmpipe without a
// GPU), then any EGL device, then the default display. SPECULUM_EGL_PLATFORM=surfaceless|device
// forces one.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "speculum/context.hpp"
#include "speculum/error.hpp"

namespace speculum {

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string eglErrorName(EGLint e) {
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return "EGL error " + std::to_string(e);
    }
}

struct Candidate {
    EGLenum platform;
    void* native;
    std::string what;
};

std::vector<Candidate> candidateDisplays() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const char* forced = std::getenv("SPECULUM_EGL_PLATFORM");
    const std::string force = forced ? forced : "";
    std::vector<Candidate> hardware, software;
    if (hasExtension(client, "EGL_EXT_platform_device") && hasExtension(client, "EGL_EXT_device_enumeration")) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
        if (count > 0 && eglQueryDevicesEXT(count, devices.data(), &count)) {
            for (EGLint i = 0; i < count; ++i) {
                const char* ext = hasExtension(client, "EGL_EXT_device_query")
                                      ? eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS)
                                      : nullptr;
                Candidate c{EGL_PLATFORM_DEVICE_EXT, devices[i], "EGL device " + std::to_string(i)};
                (hasExtension(ext, "EGL_MESA_device_software") ? software : hardware).push_back(c);
            }
        }
    }
    std::vector<Candidate> out;
    const bool surfaceless = hasExtension(client, "EGL_MESA_platform_surfaceless");
    if (force != "surfaceless") out.insert(out.end(), hardware.begin(), hardware.end());
    if (surfaceless && force != "device")
        out.push_back({EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "Mesa surfaceless"});
    if (force != "surfaceless") out.insert(out.end(), software.begin(), software.end());
    if (force.empty()) out.push_back({0, EGL_DEFAULT_DISPLAY, "default EGL display"});
    return out;
}

}  // namespace

struct HeadlessContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    ~Impl() {
        if (display != EGL_NO_DISPLAY) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
            eglTerminate(display);
        }
    }

    // Tries one display; on failure leaves this empty and returns why.
    std::string tryCreate(const Candidate& c) {
        display = c.platform ? eglGetPlatformDisplayEXT(c.platform, c.native, nullptr)
                             : eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (display == EGL_NO_DISPLAY) return c.what + ": no display";
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            display = EGL_NO_DISPLAY;
            return c.what + ": eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
        }
        if (!eglBindAPI(EGL_OPENGL_API)) return fail(c, "no desktop OpenGL API");
        EGLConfig config = nullptr;
        const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint configs = 0;
        if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1) {
            if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
                return fail(c, "no OpenGL config");
            config = EGL_NO_CONFIG_KHR;
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
        if (context == EGL_NO_CONTEXT) return fail(c, "no OpenGL 4.5 core context (" + eglErrorName(eglGetError()) + ")");
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            return fail(c, "cannot make a surfaceless context current (" + eglErrorName(eglGetError()) + ")");
        return {};
    }

    std::string fail(const Candidate& c, const std::string& why) {
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        eglTerminate(display);
        context = EGL_NO_CONTEXT;
        display = EGL_NO_DISPLAY;
        return c.what + ": " + why;
    }
};

HeadlessContext::HeadlessContext() : impl_(std::make_unique<Impl>()) {
    std::string reasons;
    for (const Candidate& c : candidateDisplays()) {
        std::string why = impl_->tryCreate(c);
        if (why.empty()) return;
        reasons += "\n  " + why;
    }
    throw Error("", "", "no EGL driver gives an OpenGL 4.5 core context without a display:" +
                            (reasons.empty() ? std::string("\n  no EGL display found") : reasons) +
                            "\ninstall Mesa (apt-get install libegl-mesa0 libgl1-mesa-dri) or a GPU driver");
}

HeadlessContext::~HeadlessContext() = default;
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;

void HeadlessContext::makeCurrent() {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
}

std::string HeadlessContext::renderer() const { return currentRendererName(); }

std::string currentRendererName() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

std::string currentGlVersion() {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return s ? s : "";
}

bool currentRendererIsSoftware() {
    const std::string r = currentRendererName();
    return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos ||
           r.find("swrast") != std::string::npos || r.find("SwiftShader") != std::string::npos;
}

}  // namespace speculum
