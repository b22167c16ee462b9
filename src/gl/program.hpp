// Shader programs built from embedded sources, with variants made by prepending #defines.
#pragma once

#include <string>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "gl/objects.hpp"

namespace speculum::gl {

struct ShaderSource {
    GLenum stage;
    std::string name;  // the embedded file, e.g. "shaders/mesh.vert", named in compile errors
};

class Program {
public:
    Program() = default;
    // Compiles and links; throws speculum::Error naming the shader file and the driver's log.
    Program(const std::vector<ShaderSource>& sources, const std::vector<std::string>& defines = {});

    GLuint id() const { return handle_.id(); }
    void use() const { glUseProgram(handle_.id()); }

    // -1 for names the linker optimised away; setting those is a no-op, as in GL.
    GLint location(const char* name) const;
    void set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
    void set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
    void set(const char* name, const glm::vec2& v) const;
    void set(const char* name, const glm::vec3& v) const;
    void set(const char* name, const glm::vec4& v) const;
    void set(const char* name, const glm::mat4& v) const;
    void set(const char* name, const glm::mat3& v) const;
    // An array of matrices from element 0 (`name` is the array's first element, "u_m[0]").
    void set(const char* name, std::span<const glm::mat4> v) const;
    void set(const char* name, std::span<const glm::mat3> v) const;
    void set(const char* name, std::span<const int> v) const;
    void set(const char* name, std::span<const glm::vec4> v) const;

private:
    ProgramHandle handle_;
    // Looked up by name without building a std::string (a draw sets some thirty uniforms).
    struct NameHash {
        using is_transparent = void;
        std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    mutable std::unordered_map<std::string, GLint, NameHash, std::equal_to<>> locations_;
};

}  // namespace speculum::gl
