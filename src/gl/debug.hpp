// GL errors made visible: a KHR_debug callback that records every error with the pass it
// happened in (debug builds, tests, SPECULUM_GL_DEBUG=1), and allocation checks that turn
// GL_OUT_OF_MEMORY into an error naming what was being allocated.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace speculum::gl {

class DebugOutput {
public:
    DebugOutput() = default;
    ~DebugOutput();
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    // Installs the callback on the current context (synchronous, so that an error is reported
    // inside the call that made it), or removes it.
    void setEnabled(bool enabled);
    bool enabled() const { return enabled_; }

    // Names the work that follows until popGroup(), in the callback's messages and in GL
    // debuggers (glPushDebugGroup). No GL call when disabled. Enabled, popGroup() also checks
    // that the group left the GL state that no PipelineState sets (pixel store alignment,
    // sRGB writes, primitive restart, ...) as it found it, and records an error otherwise.
    void pushGroup(const char* name);
    void popGroup();

    // The errors recorded since the last call, each "in <pass>: <driver message>".
    std::vector<std::string> takeErrors();

private:
    static void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                     const GLchar* message, const void* self);
    struct Group {
        std::string name;
        std::vector<int> ambient;  // the state no pass sets, when the group began
    };
    std::string path() const;
    bool enabled_ = false;
    std::vector<Group> groups_;
    std::vector<std::string> errors_;
};

// Names the enclosing block in GL error reports (DebugOutput::pushGroup/popGroup, exception-safe).
class DebugGroup {
public:
    DebugGroup(DebugOutput& output, const char* name) : output_(output) { output_.pushGroup(name); }
    ~DebugGroup() { output_.popGroup(); }
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;

private:
    DebugOutput& output_;
};

// Right after a GL allocation (buffer, texture or renderbuffer storage): throws
// speculum::Error("", what, ...) when the GL reports GL_OUT_OF_MEMORY or another error.
void checkAllocation(const std::string& what);

}  // namespace speculum::gl
