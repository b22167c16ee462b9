// Move-only RAII wrappers around GL objects, created with direct state access (glCreate*).
// The only place where GL objects are created and deleted.
#pragma once

#include <epoxy/gl.h>

#include <atomic>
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
    static GLuint create(GLenum target) { GLuint id; glCreateTextures(target, 1, &id); return id; }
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

using Buffer = Object<BufferTraits>;
using VertexArray = Object<VertexArrayTraits>;
using Texture = Object<TextureTraits>;          // Texture(GL_TEXTURE_2D)
using Renderbuffer = Object<RenderbufferTraits>;
using Framebuffer = Object<FramebufferTraits>;
using Query = Object<QueryTraits>;              // Query(GL_TIME_ELAPSED)
using Shader = Object<ShaderTraits>;            // Shader(GL_VERTEX_SHADER)
using ProgramHandle = Object<ProgramTraits>;

}  // namespace speculum::gl
