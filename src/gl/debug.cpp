// KHR_debug error recording and allocation checks.
#include "gl/debug.hpp"

#include <cstdio>

#include "speculum/error.hpp"

namespace speculum::gl {

namespace {

std::string hex(GLenum value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04x", value);
    return text;
}

}  // namespace

DebugOutput::~DebugOutput() {
    if (enabled_) setEnabled(false);
}

void DebugOutput::setEnabled(bool enabled) {
    if (enabled == enabled_) return;
    enabled_ = enabled;
    groups_.clear();
    if (enabled) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(&DebugOutput::onMessage, this);
        // Errors only: performance and portability notes are not failures.
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
        glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    } else {
        glDebugMessageCallback(nullptr, nullptr);
        glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDisable(GL_DEBUG_OUTPUT);
    }
}

void DebugOutput::pushGroup(const char* name) {
    if (!enabled_) return;
    groups_.emplace_back(name);
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name);
}

void DebugOutput::popGroup() {
    if (!enabled_ || groups_.empty()) return;
    groups_.pop_back();
    glPopDebugGroup();
}

std::vector<std::string> DebugOutput::takeErrors() {
    std::vector<std::string> out;
    out.swap(errors_);
    return out;
}

void GLAPIENTRY DebugOutput::onMessage(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message,
                                       const void* self) {
    if (type != GL_DEBUG_TYPE_ERROR) return;
    auto* output = static_cast<DebugOutput*>(const_cast<void*>(self));
    std::string where;
    for (const std::string& g : output->groups_) where += (where.empty() ? "" : "/") + g;
    const std::string text = length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : message;
    output->errors_.push_back("in " + (where.empty() ? std::string("no pass") : where) + ": " + text);
}

void checkAllocation(const std::string& what) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {}  // one report is enough
    if (error == GL_OUT_OF_MEMORY)
        throw Error("", what, "out of GPU memory (GL_OUT_OF_MEMORY) while allocating it");
    throw Error("", what, "the GL refused to allocate it (error " + hex(error) + ")");
}

}  // namespace speculum::gl
