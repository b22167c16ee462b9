// Framebuffer completeness.
#include "gl/framebuffer.hpp"

#include <cstdio>

#include "speculum/error.hpp"

namespace speculum::gl {

void checkFramebufferComplete(GLuint framebuffer, const std::string& what) {
    const GLenum status = glCheckNamedFramebufferStatus(framebuffer, GL_DRAW_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return;
    char code[16];
    std::snprintf(code, sizeof code, "0x%x", status);
    throw Error("", what, std::string("framebuffer is incomplete (status ") + code + ")");
}

}  // namespace speculum::gl
