// Multisampled framebuffer with stencil, resolve and read-back.
#include "render/render_target.hpp"

#include "gl/debug.hpp"
#include "gl/framebuffer.hpp"
#include "shaders/common.glsl"
#include "speculum/context.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "speculum/error.hpp"
#include "util/memory.hpp"

namespace speculum {

void RenderTarget::ensure(int width, int height, int samples, bool ssr_gbuffer) {
    const GLint max_size = gl::getInteger(GL_MAX_RENDERBUFFER_SIZE),
                max_fb_width = gl::getInteger(GL_MAX_FRAMEBUFFER_WIDTH),
                max_fb_height = gl::getInteger(GL_MAX_FRAMEBUFFER_HEIGHT);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width > std::min(max_size, max_fb_width) || height > std::min(max_size, max_fb_height))
        throw Error("", "", "image size " + size + " exceeds this GL driver's limit of " +
                                std::to_string(std::min(max_size, max_fb_width)) + "x" +
                                std::to_string(std::min(max_size, max_fb_height)) + " pixels");
    samples = gl::supportedSamples(samples);
    if (width == width_ && height == height_ && samples == samples_ && framebuffer_ && ssr_gbuffer == hasSsrGbuffer())
        return;

    // Radiance (RGBA16F) and depth-stencil (D24S8) per sample, the displayed image and the image
    // read back: refused up front where a software rasteriser could not hold them in memory.
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    const std::uint64_t bytes = pixels * (std::uint64_t(samples) * (ssr_gbuffer ? 36 : 12) + 4 + 4);
    const std::string what = size + " with " + std::to_string(samples) + "x MSAA";
    if (currentRendererIsSoftware()) {
        const std::uint64_t available = availablePhysicalMemory();
        if (available && bytes > available / 2)
            throw Error("", "", "image size " + what + " needs " + formatGib(bytes) + " of render targets, more than half of the " +
                                    formatGib(available) + " of memory available: use a smaller --size or render.msaa");
    }
    width_ = width;
    height_ = height;
    samples_ = samples;
    const GLsizei s = samples > 1 ? samples : 0;
    // A texture either way, which the display pass reads: with MSAA it averages the samples
    // itself (display.frag's SAMPLES), so no resolve blit stores them first.
    radiance_ = gl::Texture(samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D);
    if (samples > 1) {
        radiance_.storageMultisample(samples, GL_RGBA16F, width, height);
        radiance_samples_ = std::max(radiance_.samples(), 1);
    } else {
        radiance_samples_ = 1;
        radiance_.storage(1, GL_RGBA16F, width, height);
        radiance_.setFilter(GL_NEAREST, GL_NEAREST);
    }
    depth_stencil_ = gl::Renderbuffer::create();
    depth_stencil_.storage(GL_DEPTH24_STENCIL8, width, height, s);
    gl::checkAllocation("render target " + what);
    framebuffer_ = gl::Framebuffer::create();
    framebuffer_.attach(GL_COLOR_ATTACHMENT0, radiance_, 0);
    framebuffer_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil_);
    ssr_normal_.reset();
    ssr_weight_.reset();
    ssr_fallback_.reset();
    if (ssr_gbuffer) {
        gl::Renderbuffer* gbuffer[] = {&ssr_normal_, &ssr_weight_, &ssr_fallback_};
        for (int i = 0; i < 3; ++i) {
            *gbuffer[i] = gl::Renderbuffer::create();
            gbuffer[i]->storage(GL_RGBA16F, width, height, s);
            framebuffer_.attach(GLenum(GL_COLOR_ATTACHMENT1 + i), *gbuffer[i]);
        }
        gl::checkAllocation("SSR inputs " + what);
    }
    const auto incomplete = [&](const char* which) {
        framebuffer_.reset();  // the next frame tries again rather than drawing into nothing
        throw Error("", "", "the GL driver could not make a " + what + " " + which + " (" + formatGib(bytes) +
                                " in all): use a smaller --size or render.msaa");
    };
    if (!framebuffer_.complete()) incomplete("render target");

    displayed_color_ = gl::Renderbuffer::create();
    // sRGB storage: the display pass writes tone-mapped linear values and the store encodes them
    // (the transfer function in the shader cost llvmpipe two thirds of the pass); the bytes read
    // back and blitted to the window are the encoded ones.
    displayed_color_.storage(GL_SRGB8_ALPHA8, width, height);
    gl::checkAllocation("display target " + size);
    displayed_ = gl::Framebuffer::create();
    displayed_.attach(GL_COLOR_ATTACHMENT0, displayed_color_);
    if (!displayed_.complete()) incomplete("display target");
    displayed_direct_.reset();
    if (samples == 1) {
        displayed_direct_ = gl::Framebuffer::create();
        displayed_direct_.attach(GL_COLOR_ATTACHMENT0, displayed_color_);
        displayed_direct_.attach(GL_DEPTH_STENCIL_ATTACHMENT, depth_stencil_);
        if (!displayed_direct_.complete()) incomplete("display target with depth");
    }
}

void RenderTarget::setSsrGbufferWrites(bool on) {
    if (hasSsrGbuffer()) framebuffer_.setDrawBuffers(on ? 4 : 1);
}

void RenderTarget::clearSsrGbuffer() {
    if (!hasSsrGbuffer()) return;
    framebuffer_.setDrawBuffers(4);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int i = 1; i < 4; ++i) framebuffer_.clearDrawBuffer(i, zero);
    framebuffer_.setDrawBuffers(1);
}

void RenderTarget::resolve(const gl::Program& display, GLuint empty_vertex_array) const {
    gl::apply(gl::presets::fullscreen({displayed_.id(), width_, height_, true}));
    display.use();
    radiance_.bind(gpu::kSourceUnit);
    gl::drawFullscreenTriangle(empty_vertex_array);
    gl::bindTextureUnit(gpu::kSourceUnit, 0);
}

void RenderTarget::blitTo(GLuint framebuffer) const { displayed_.blitColorTo(framebuffer, width_, height_); }

Image RenderTarget::readResolved() const {
    Image image{width_, height_, std::vector<std::uint8_t>(std::size_t(width_) * height_ * 4)};
    displayed_.readColor(width_, height_, image.rgba.data());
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
