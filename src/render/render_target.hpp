// The renderer's own framebuffer: multisampled colour (RGBA8) with depth and an 8-bit stencil,
// and a single-sampled copy to read back.
#pragma once

#include "gl/objects.hpp"
#include "gl/state.hpp"
#include "speculum/image.hpp"

namespace speculum {

class RenderTarget {
public:
    // Recreates the attachments when the size or sample count changes. Throws speculum::Error
    // when the framebuffer is incomplete (e.g. the size exceeds GL_MAX_RENDERBUFFER_SIZE).
    void ensure(int width, int height, int samples);
    // The multisampled framebuffer as the passes' target.
    gl::TargetState drawTarget() const { return {framebuffer_.id(), width_, height_}; }
    // Resolves the samples into `framebuffer` (0: the default one).
    void blitTo(GLuint framebuffer) const;
    // Resolves the samples into the single-sampled copy.
    void resolve() const { blitTo(resolved_.id()); }
    // Reads the resolved copy back; row 0 of the image is the top row.
    Image readResolved() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_ = 0, height_ = 0, samples_ = 0;
    gl::Framebuffer framebuffer_;
    gl::Renderbuffer color_, depth_stencil_;
    gl::Framebuffer resolved_;
    gl::Renderbuffer resolved_color_;
};

}  // namespace speculum
