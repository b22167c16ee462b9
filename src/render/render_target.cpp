// Multisampled framebuffer with stencil, resolve and read-back.
#include "render/render_target.hpp"

#include "gl/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "speculum/error.hpp"

namespace speculum {


void RenderTarget::ensure(int width, int height, int samples) {
    GLint max_samples = 1, max_size = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size)
        throw Error("", "", "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds this GL driver's limit of " + std::to_string(max_size) + " pixels a side");
    samples = std::clamp(samples, 1, std::max(max_samples, 1));
    if (width == width_ && height == height_ && samples == samples_ && framebuffer_) return;

    width_ = width;
    height_ = height;
    samples_ = samples;
    const GLsizei s = samples > 1 ? samples : 0;
    color_ = gl::Renderbuffer::create();
    depth_stencil_ = gl::Renderbuffer::create();
    glNamedRenderbufferStorageMultisample(color_.id(), s, GL_RGBA8, width, height);
    glNamedRenderbufferStorageMultisample(depth_stencil_.id(), s, GL_DEPTH24_STENCIL8, width, height);
    framebuffer_ = gl::Framebuffer::create();
    glNamedFramebufferRenderbuffer(framebuffer_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    glNamedFramebufferRenderbuffer(framebuffer_.id(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_stencil_.id());
    gl::checkFramebufferComplete(framebuffer_.id(), "render target");

    resolved_color_ = gl::Renderbuffer::create();
    glNamedRenderbufferStorage(resolved_color_.id(), GL_RGBA8, width, height);
    resolved_ = gl::Framebuffer::create();
    glNamedFramebufferRenderbuffer(resolved_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color_.id());
    gl::checkFramebufferComplete(resolved_.id(), "resolve target");
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void RenderTarget::blitTo(GLuint framebuffer) const {
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(framebuffer_.id(), framebuffer, 0, 0, width_, height_, 0, 0, width_, height_,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image RenderTarget::readResolved() const {
    Image image{width_, height_, std::vector<std::uint8_t>(std::size_t(width_) * height_ * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's row 0 is the bottom one; images start at the top.
    const std::size_t row = std::size_t(width_) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < height_ / 2; ++y) {
        std::uint8_t* a = image.rgba.data() + y * row;
        std::uint8_t* b = image.rgba.data() + (height_ - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return image;
}

}  // namespace speculum
