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

// State that no PipelineState sets, so a pass must leave it as it found it: what a later pass
// (or the caller's own GL code, in a window) would otherwise inherit by accident.
struct AmbientState {
    GLenum name;
    const char* label;
    bool capability;  // glIsEnabled rather than glGetIntegerv
};
constexpr AmbientState kAmbientState[] = {
    {GL_UNPACK_ALIGNMENT, "GL_UNPACK_ALIGNMENT", false},
    {GL_PACK_ALIGNMENT, "GL_PACK_ALIGNMENT", false},
    {GL_ACTIVE_TEXTURE, "GL_ACTIVE_TEXTURE", false},
    {GL_PRIMITIVE_RESTART, "GL_PRIMITIVE_RESTART", true},
    {GL_SAMPLE_ALPHA_TO_COVERAGE, "GL_SAMPLE_ALPHA_TO_COVERAGE", true},
    {GL_MULTISAMPLE, "GL_MULTISAMPLE", true},
    {GL_TEXTURE_CUBE_MAP_SEAMLESS, "GL_TEXTURE_CUBE_MAP_SEAMLESS", true},
};

std::vector<int> readAmbientState() {
    std::vector<int> values;
    for (const AmbientState& s : kAmbientState) {
        GLint v = 0;
        if (s.capability)
            v = glIsEnabled(s.name) ? 1 : 0;
        else
            glGetIntegerv(s.name, &v);
        values.push_back(v);
    }
    return values;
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
    groups_.push_back({name, readAmbientState()});
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name);
}

void DebugOutput::popGroup() {
    if (!enabled_ || groups_.empty()) return;
    const std::vector<int> now = readAmbientState();
    const std::vector<int>& before = groups_.back().ambient;
    for (std::size_t i = 0; i < now.size(); ++i)
        if (now[i] != before[i])
            errors_.push_back("in " + path() + ": the pass left " + kAmbientState[i].label + " changed (" +
                              std::to_string(before[i]) + " before, " + std::to_string(now[i]) + " after)");
    groups_.pop_back();
    glPopDebugGroup();
}

std::string DebugOutput::path() const {
    std::string where;
    for (const Group& g : groups_) where += (where.empty() ? "" : "/") + g.name;
    return where.empty() ? std::string("no pass") : where;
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
    const std::string text = length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : message;
    output->errors_.push_back("in " + output->path() + ": " + text);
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
