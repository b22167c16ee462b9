// The renderer's own framebuffer: multisampled radiance (RGBA16F) with depth and an 8-bit
// stencil, and the displayed image (sRGB-encoded RGBA8) made from it by the display pass.
#pragma once

#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/state.hpp"
#include "speculum/image.hpp"

namespace speculum {

class RenderTarget {
public:
    // Recreates the attachments when the size or sample count changes. Throws speculum::Error
    // when the framebuffer is incomplete (e.g. the size exceeds GL_MAX_RENDERBUFFER_SIZE).
    // With `ssr_gbuffer`, three more colour attachments (RGBA16F, same samples) for the
    // screen-space reflections' inputs, which only the camera's scene pass writes (SsrGbuffer).
    void ensure(int width, int height, int samples, bool ssr_gbuffer = false);
    bool hasSsrGbuffer() const { return static_cast<bool>(ssr_normal_); }
    // Passes draw into attachment 0 alone, except the one that writes the SSR inputs too (all four).
    void setSsrGbufferWrites(bool on);
    // The SSR inputs cleared to zero (no surface): sky, mirrors and reflected views stay so.
    void clearSsrGbuffer();
    // The multisampled framebuffer: attachment 0 radiance, 1..3 the SSR inputs (when made).
    const gl::Framebuffer& framebuffer() const { return framebuffer_; }
    // The multisampled framebuffer as the passes' target.
    gl::TargetState drawTarget() const { return {framebuffer_.id(), width_, height_}; }
    // With one sample: the displayed image itself with the depth-stencil buffer, for a frame
    // whose camera view is its last pass and writes displayed colour (tone mapped, encoded by
    // the sRGB store): the radiance attachment and the display pass are skipped. Empty with MSAA.
    gl::TargetState displayedDrawTarget() const { return {displayed_direct_.id(), width_, height_, true}; }
    bool canDrawDisplayed() const { return static_cast<bool>(displayed_direct_); }
    // drawTarget()'s radiance, as a texture (its colour attachment): GL_TEXTURE_2D with one
    // sample, GL_TEXTURE_2D_MULTISAMPLE with more.
    GLuint radianceTexture() const { return radiance_.id(); }
    // The samples per pixel the radiance holds (1 without MSAA): at least those asked for.
    int samples() const { return radiance_samples_; }
    // Averages the samples' radiance and applies the display transform into the displayed
    // image, in one pass (`display`: Programs::display(samples())): light is averaged, then
    // tone mapped.
    void resolve(const gl::Program& display, GLuint empty_vertex_array) const;
    // Copies the displayed image (after resolve) into `framebuffer` (0: the default one).
    void blitTo(GLuint framebuffer) const;
    // Reads the displayed image back; row 0 of the image is the top row.
    Image readResolved() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_ = 0, height_ = 0, samples_ = 0;  // samples_: as asked for (to GL_MAX_SAMPLES)
    int radiance_samples_ = 1;                   // as the driver made them
    gl::Framebuffer framebuffer_;
    gl::Texture radiance_;  // attachment 0
    gl::Renderbuffer depth_stencil_;
    gl::Renderbuffer ssr_normal_, ssr_weight_, ssr_fallback_;  // see ensure()
    gl::Framebuffer displayed_;       // the display transform applied: RGBA8
    gl::Renderbuffer displayed_color_;
    gl::Framebuffer displayed_direct_;  // displayed_color_ with depth_stencil_ (one sample only)
};

}  // namespace speculum
