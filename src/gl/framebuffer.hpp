// Framebuffer completeness, checked right after attaching, as an error naming what was built.
#pragma once

#include <epoxy/gl.h>

#include <string>

namespace speculum::gl {

// Throws speculum::Error("", what, "framebuffer is incomplete (status 0x...)").
void checkFramebufferComplete(GLuint framebuffer, const std::string& what);

}  // namespace speculum::gl
