// Move-only RAII wrappers around GL objects, created with direct state access (glCreate*;
// a texture view's name by glGenTextures, as glTextureView needs).
// The only place where GL objects are created and deleted.
#pragma once

#include <epoxy/gl.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace speculum::gl {

// How many GL objects the wrappers hold now, all kinds together: a soak test's measure that
// frames leak none.
inline std::atomic<long> live_objects{0};

// Owns one GL name; Traits supplies create/destroy. Copy is deleted; move empties the source.
template <typename Traits>
class Object {
public:
    Object() = default;
    explicit Object(GLenum target) : id_(Traits::create(target)) { counted(); }
    static Object create() { Object o; o.id_ = Traits::create(0); o.counted(); return o; }
    ~Object() { reset(); }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) {
            Traits::destroy(id_);
            --live_objects;
        }
        id_ = 0;
    }

private:
    void counted() {
        if (id_) ++live_objects;
    }

    GLuint id_ = 0;
};

struct BufferTraits {
    static GLuint create(GLenum) { GLuint id; glCreateBuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static GLuint create(GLenum) { GLuint id; glCreateVertexArrays(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
    // Target 0: a name with no target yet (glGenTextures), which glTextureView needs.
    static GLuint create(GLenum target) {
        GLuint id;
        if (target) glCreateTextures(target, 1, &id); else glGenTextures(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct RenderbufferTraits {
    static GLuint create(GLenum) { GLuint id; glCreateRenderbuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct FramebufferTraits {
    static GLuint create(GLenum) { GLuint id; glCreateFramebuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct QueryTraits {
    static GLuint create(GLenum target) { GLuint id; glCreateQueries(target, 1, &id); return id; }
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};
struct ShaderTraits {
    static GLuint create(GLenum stage) { return glCreateShader(stage); }
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramTraits {
    static GLuint create(GLenum) { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

using ProgramHandle = Object<ProgramTraits>;
using Shader = Object<ShaderTraits>;  // Shader(GL_VERTEX_SHADER)

// The typed objects: ownership from Object, and the few operations the renderer uses, so that
// rendering code makes no raw GL call. Each is a thin, named DSA call.

class Buffer : public Object<BufferTraits> {
public:
    Buffer() = default;
    static Buffer create() { return Buffer(Object::create()); }
    // Immutable storage filled from `data` (glNamedBufferStorage).
    void storage(std::size_t bytes, const void* data);
    // Mutable storage of `bytes`, contents undefined; calling it again orphans the old storage
    // so that draws still reading it need not be waited for.
    void allocateDynamic(std::size_t bytes);
    void write(std::size_t offset, std::size_t bytes, const void* data);
    void bindUniformRange(GLuint binding, std::size_t offset, std::size_t bytes) const;

private:
    explicit Buffer(Object&& o) : Object(std::move(o)) {}
};

class VertexArray : public Object<VertexArrayTraits> {
public:
    VertexArray() = default;
    static VertexArray create() { return VertexArray(Object::create()); }
    // Float attribute `location` with `components` floats at `offset` in vertex buffer binding 0.
    void floatAttribute(GLuint location, GLint components, std::size_t offset);
    // Unsigned bytes read as floats in 0..1 (normalised), as glTF's normalised colours.
    void normalizedByteAttribute(GLuint location, GLint components, std::size_t offset);
    void vertexBuffer(const Buffer& buffer, GLsizei stride);
    void elementBuffer(const Buffer& buffer);
    void bind() const;

private:
    explicit VertexArray(Object&& o) : Object(std::move(o)) {}
};

class Texture : public Object<TextureTraits> {
public:
    Texture() = default;
    explicit Texture(GLenum target) : Object(target) {}  // GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP
    // The texels of `source`'s `levels` levels and `layers` layers (faces), all from the first,
    // seen as `target` (glTextureView): a cube map as a GL_TEXTURE_2D_ARRAY of its six faces,
    // read with 2D filtering. `source` needs immutable storage (storage(), storageLayers()).
    static Texture viewOf(const Texture& source, GLenum target, GLenum internal_format, int levels, int layers);
    void storage(int levels, GLenum internal_format, int width, int height);
    // GL_TEXTURE_2D_MULTISAMPLE: `samples` per texel at the standard (fixed) sample locations,
    // read by texelFetch(sampler2DMS, texel, sample).
    // The driver may give more samples than asked for (llvmpipe makes 2 into 4): samples()
    // says how many it holds.
    void storageMultisample(int samples, GLenum internal_format, int width, int height);
    int samples() const;
    // Array textures (GL_TEXTURE_2D_ARRAY; GL_TEXTURE_CUBE_MAP_ARRAY with layers = 6 × cubes).
    void storageLayers(int levels, GLenum internal_format, int width, int height, int layers);
    // Depth textures sampled through shadow samplers: texture() returns the share of the
    // filtered texels whose depth passes `reference <= stored` (bilinear PCF where LINEAR).
    void setDepthCompare();
    // Texels of level 0 (of cube face `layer`, or of a 2D texture for layer −1), rows tightly
    // packed (unpack alignment 1, put back to GL's default of 4 afterwards).
    void upload(int layer, int width, int height, GLenum format, GLenum type, const void* pixels);
    void generateMipmaps();
    void setFilter(GLenum min_filter, GLenum mag_filter);
    void setWrap(GLenum s, GLenum t, GLenum r = GL_REPEAT);
    void setMaxLevel(int level);
    // The levels sampling may read: a pass that draws into one level while reading the one
    // below restricts sampling to that one, so that no level is both read and written.
    void setLevelRange(int base, int max);
    void clearLevel(int level);  // to zero (RGBA floats)
    // Texels of `level` in `format`/`type` (GL_RED, GL_FLOAT), bottom row first, tightly packed.
    void readLevel(int level, GLenum format, GLenum type, std::size_t bytes, void* out) const;
    // RGBA floats of one face of a cube map's `level`, `size` texels a side.
    void readFace(int face, int size, float* out, std::size_t bytes, int level = 0) const;
    void bind(GLuint unit) const;
    // Copies cube faces first_face .. first_face + count − 1 of level 0 into level 0 of `to`
    // (same size and format): one copy for all six, not six.
    void copyFacesTo(const Texture& to, int first_face, int count, int size) const;

private:
    explicit Texture(Object&& o) : Object(std::move(o)) {}
};

// Binds texture `texture` (0: none) to `unit`: for ids held in a pass's inputs.
void bindTextureUnit(GLuint unit, GLuint texture);

class Renderbuffer : public Object<RenderbufferTraits> {
public:
    Renderbuffer() = default;
    static Renderbuffer create() { return Renderbuffer(Object::create()); }
    void storage(GLenum internal_format, int width, int height, int samples = 0);

private:
    explicit Renderbuffer(Object&& o) : Object(std::move(o)) {}
};

class Framebuffer : public Object<FramebufferTraits> {
public:
    Framebuffer() = default;
    static Framebuffer create() { return Framebuffer(Object::create()); }
    void attach(GLenum attachment, const Renderbuffer& renderbuffer);
    // A texture's level (a cube map: all six faces, layered); `layer` ≥ 0: one cube face.
    void attach(GLenum attachment, const Texture& texture, int level, int layer = -1);
    // A depth-only framebuffer: no colour is drawn or read.
    void setNoColorBuffers();
    bool complete() const;
    // Draws into colour attachments 0 .. count − 1 (a pass writing several outputs), or 0 alone.
    void setDrawBuffers(int count);
    // Clears draw buffer `index` (set by setDrawBuffers) to `rgba`, whatever the scissor and the
    // colour mask: they are opened first.
    void clearDrawBuffer(int index, const float rgba[4]);
    // Copies colour into `to` (0: the default framebuffer), nearest, the scissor off.
    void blitColorTo(GLuint to, int width, int height) const;
    // The same from colour attachment `index` (a multisampled one: its samples averaged); reads
    // from attachment 0 again afterwards.
    void blitAttachmentTo(int index, GLuint to, int width, int height) const;
    // Copies depth and stencil into `to` (multisampled: one sample each).
    void blitDepthTo(GLuint to, int width, int height) const;
    // Copies colour and depth into `to`: a multisampled target's resolve (depth takes one sample).
    void blitColorDepthTo(GLuint to, int width, int height) const;
    // RGBA8 pixels of colour attachment 0, bottom row first, rows tightly packed.
    void readColor(int width, int height, std::uint8_t* out) const;

private:
    explicit Framebuffer(Object&& o) : Object(std::move(o)) {}
};

class Query : public Object<QueryTraits> {
public:
    Query() = default;
    explicit Query(GLenum target) : Object(target) {}  // GL_TIME_ELAPSED
    void begin() const { glBeginQuery(GL_TIME_ELAPSED, id()); }
    static void end() { glEndQuery(GL_TIME_ELAPSED); }
    // Waits for the result.
    std::uint64_t nanoseconds() const;
};

// Draw calls: the bound program and vertex array.
void drawFullscreenTriangle(GLuint empty_vertex_array);
// `index_count` indices of the element buffer from `first_index` on, each index plus
// `base_vertex` (a mesh's first vertex in a buffer that holds several).
void drawIndexedTriangles(const VertexArray& vertex_array, GLsizei index_count, GLsizei first_index = 0,
                          GLint base_vertex = 0);
// Several runs of the element buffer in one call: run i is index_counts[i] indices from
// first_indices[i] on, each plus base_vertices[i].
void drawIndexedTriangleRuns(const VertexArray& vertex_array, std::span<const GLsizei> index_counts,
                             std::span<const GLsizei> first_indices, std::span<const GLint> base_vertices);
void drawLines(const VertexArray& vertex_array, GLsizei vertex_count);
// Waits until the GL has finished all work submitted so far.
void finish();
GLint getInteger(GLenum name);
// `samples` per pixel as a multisampled attachment may hold them: 1 to GL_MAX_SAMPLES (the GL
// refuses more rather than clamping).
int supportedSamples(int samples);

}  // namespace speculum::gl
