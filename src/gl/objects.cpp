// The typed GL objects' operations: one DSA call each (objects.hpp).
#include "gl/objects.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace speculum::gl {

void Buffer::storage(std::size_t bytes, const void* data) {
    glNamedBufferStorage(id(), static_cast<GLsizeiptr>(bytes), data, 0);
}

void Buffer::allocateDynamic(std::size_t bytes) {
    glNamedBufferData(id(), static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_DRAW);
}

void Buffer::write(std::size_t offset, std::size_t bytes, const void* data) {
    glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::bindUniformRange(GLuint binding, std::size_t offset, std::size_t bytes) const {
    glBindBufferRange(GL_UNIFORM_BUFFER, binding, id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes));
}

void VertexArray::floatAttribute(GLuint location, GLint components, std::size_t offset) {
    glEnableVertexArrayAttrib(id(), location);
    glVertexArrayAttribFormat(id(), location, components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
    glVertexArrayAttribBinding(id(), location, 0);
}

void VertexArray::normalizedByteAttribute(GLuint location, GLint components, std::size_t offset) {
    glEnableVertexArrayAttrib(id(), location);
    glVertexArrayAttribFormat(id(), location, components, GL_UNSIGNED_BYTE, GL_TRUE, static_cast<GLuint>(offset));
    glVertexArrayAttribBinding(id(), location, 0);
}

void VertexArray::vertexBuffer(const Buffer& buffer, GLsizei stride) {
    glVertexArrayVertexBuffer(id(), 0, buffer.id(), 0, stride);
}

void VertexArray::elementBuffer(const Buffer& buffer) { glVertexArrayElementBuffer(id(), buffer.id()); }

void VertexArray::bind() const { glBindVertexArray(id()); }

Texture Texture::viewOf(const Texture& source, GLenum target, GLenum internal_format, int levels, int layers) {
    Texture view(Object::create());
    glTextureView(view.id(), target, source.id(), internal_format, 0, static_cast<GLuint>(levels), 0,
                  static_cast<GLuint>(layers));
    return view;
}

void Texture::storage(int levels, GLenum internal_format, int width, int height) {
    glTextureStorage2D(id(), levels, internal_format, width, height);
}

void Texture::storageMultisample(int samples, GLenum internal_format, int width, int height) {
    glTextureStorage2DMultisample(id(), samples, internal_format, width, height, GL_TRUE);
}

int Texture::samples() const {
    GLint samples = 0;
    glGetTextureLevelParameteriv(id(), 0, GL_TEXTURE_SAMPLES, &samples);
    return samples;
}

void Texture::storageLayers(int levels, GLenum internal_format, int width, int height, int layers) {
    glTextureStorage3D(id(), levels, internal_format, width, height, layers);
}

void Texture::setDepthCompare() {
    glTextureParameteri(id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

void Texture::upload(int layer, int width, int height, GLenum format, GLenum type, const void* pixels) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (layer < 0)
        glTextureSubImage2D(id(), 0, 0, 0, width, height, format, type, pixels);
    else
        glTextureSubImage3D(id(), 0, 0, 0, layer, width, height, 1, format, type, pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void Texture::generateMipmaps() { glGenerateTextureMipmap(id()); }

void Texture::setFilter(GLenum min_filter, GLenum mag_filter) {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag_filter));
}

void Texture::setWrap(GLenum s, GLenum t, GLenum r) {
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(s));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(t));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_R, static_cast<GLint>(r));
}

void Texture::setMaxLevel(int level) { glTextureParameteri(id(), GL_TEXTURE_MAX_LEVEL, level); }

void Texture::setLevelRange(int base, int max) {
    glTextureParameteri(id(), GL_TEXTURE_BASE_LEVEL, base);
    glTextureParameteri(id(), GL_TEXTURE_MAX_LEVEL, max);
}

void Texture::clearLevel(int level) {
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearTexImage(id(), level, GL_RGBA, GL_FLOAT, zero);
}

void Texture::readFace(int face, int size, float* out, std::size_t bytes, int level) const {
    glGetTextureSubImage(id(), level, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bytes), out);
}

void Texture::bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

void Texture::copyFacesTo(const Texture& to, int first_face, int count, int size) const {
    glCopyImageSubData(id(), GL_TEXTURE_CUBE_MAP, 0, 0, 0, first_face, to.id(), GL_TEXTURE_CUBE_MAP, 0, 0, 0,
                       first_face, size, size, count);
}

void Texture::readLevel(int level, GLenum format, GLenum type, std::size_t bytes, void* out) const {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(id(), level, format, type, GLsizei(bytes), out);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

void bindTextureUnit(GLuint unit, GLuint texture) { glBindTextureUnit(unit, texture); }

void Renderbuffer::storage(GLenum internal_format, int width, int height, int samples) {
    glNamedRenderbufferStorageMultisample(id(), samples, internal_format, width, height);
}

void Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) {
    glNamedFramebufferRenderbuffer(id(), attachment, GL_RENDERBUFFER, renderbuffer.id());
}

void Framebuffer::attach(GLenum attachment, const Texture& texture, int level, int layer) {
    if (layer < 0)
        glNamedFramebufferTexture(id(), attachment, texture.id(), level);
    else
        glNamedFramebufferTextureLayer(id(), attachment, texture.id(), level, layer);
}

void Framebuffer::setNoColorBuffers() {
    glNamedFramebufferDrawBuffer(id(), GL_NONE);
    glNamedFramebufferReadBuffer(id(), GL_NONE);
}

bool Framebuffer::complete() const {
    return glCheckNamedFramebufferStatus(id(), GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void Framebuffer::setDrawBuffers(int count) {
    GLenum buffers[8];
    for (int i = 0; i < count && i < 8; ++i) buffers[i] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    glNamedFramebufferDrawBuffers(id(), count < 8 ? count : 8, buffers);
}

void Framebuffer::clearDrawBuffer(int index, const float rgba[4]) {
    glDisable(GL_SCISSOR_TEST);
    glColorMaski(GLuint(index), GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearNamedFramebufferfv(id(), GL_COLOR, index, rgba);
}

void Framebuffer::blitAttachmentTo(int index, GLuint to, int width, int height) const {
    glDisable(GL_SCISSOR_TEST);
    glNamedFramebufferReadBuffer(id(), GLenum(GL_COLOR_ATTACHMENT0 + index));
    glBlitNamedFramebuffer(id(), to, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glNamedFramebufferReadBuffer(id(), GL_COLOR_ATTACHMENT0);
}

void Framebuffer::blitDepthTo(GLuint to, int width, int height) const {
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(id(), to, 0, 0, width, height, 0, 0, width, height,
                           GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
}

void Framebuffer::blitColorTo(GLuint to, int width, int height) const {
    // A blit honours the scissor: opened here, and every pass sets its own when it begins.
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(id(), to, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void Framebuffer::blitColorDepthTo(GLuint to, int width, int height) const {
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(id(), to, 0, 0, width, height, 0, 0, width, height,
                           GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

void Framebuffer::readColor(int width, int height, std::uint8_t* out) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

std::uint64_t Query::nanoseconds() const {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(id(), GL_QUERY_RESULT, &ns);
    return ns;
}

void drawFullscreenTriangle(GLuint empty_vertex_array) {
    glBindVertexArray(empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void drawIndexedTriangles(const VertexArray& vertex_array, GLsizei index_count, GLsizei first_index,
                          GLint base_vertex) {
    vertex_array.bind();
    glDrawElementsBaseVertex(GL_TRIANGLES, index_count, GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first_index) * sizeof(GLuint)),
                             base_vertex);
}

void drawIndexedTriangleRuns(const VertexArray& vertex_array, std::span<const GLsizei> index_counts,
                             std::span<const GLsizei> first_indices, std::span<const GLint> base_vertices) {
    if (index_counts.empty()) return;
    vertex_array.bind();
    // glMultiDrawElementsBaseVertex takes byte offsets into the element buffer, as pointers.
    thread_local std::vector<const void*> offsets;
    offsets.resize(first_indices.size());
    for (std::size_t i = 0; i < first_indices.size(); ++i)
        offsets[i] = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first_indices[i]) * sizeof(GLuint));
    glMultiDrawElementsBaseVertex(GL_TRIANGLES, index_counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                  static_cast<GLsizei>(index_counts.size()), base_vertices.data());
}

void drawLines(const VertexArray& vertex_array, GLsizei vertex_count) {
    vertex_array.bind();
    glDrawArrays(GL_LINES, 0, vertex_count);
}

void finish() { glFinish(); }

GLint getInteger(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

int supportedSamples(int samples) { return std::clamp(samples, 1, std::max(getInteger(GL_MAX_SAMPLES), 1)); }

}  // namespace speculum::gl
