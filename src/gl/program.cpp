// Shader compilation and linking with errors that name the file and carry the driver's log.
#include "gl/program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "resources/resources.hpp"
#include "speculum/error.hpp"

namespace speculum::gl {

namespace {

std::string infoLog(GLuint id, bool program) {
    GLint length = 0;
    program ? glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    program ? glGetProgramInfoLog(id, length, nullptr, log.data())
            : glGetShaderInfoLog(id, length, nullptr, log.data());
    return log.c_str();
}

std::string sourceText(const std::string& name) {
    auto resource = findResource(name);
    if (!resource) throw Error(name, "", "shader is not embedded in the library");
    return std::string(resource->text());
}

}  // namespace

Program::Program(const std::vector<ShaderSource>& sources, const std::vector<std::string>& defines) {
    // "#version" first, then the variant's defines, then the header shared with C++, then the
    // file; "#line 1" keeps the driver's line numbers those of the file.
    std::string prologue = "#version 450 core\n";
    for (const std::string& d : defines) prologue += "#define " + d + "\n";
    prologue += sourceText("shaders/common.glsl") + "\n#line 1\n";

    handle_ = ProgramHandle::create();
    std::vector<Shader> shaders;
    for (const ShaderSource& src : sources) {
        Shader shader(src.stage);
        const std::string text = prologue + sourceText(src.name);
        const char* ptr = text.c_str();
        glShaderSource(shader.id(), 1, &ptr, nullptr);
        glCompileShader(shader.id());
        GLint ok = 0;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) throw Error(src.name, "", "shader does not compile:\n" + infoLog(shader.id(), false));
        glAttachShader(handle_.id(), shader.id());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(handle_.id());
    GLint ok = 0;
    glGetProgramiv(handle_.id(), GL_LINK_STATUS, &ok);
    if (!ok) throw Error(sources.front().name, "", "program does not link:\n" + infoLog(handle_.id(), true));
    for (const Shader& s : shaders) glDetachShader(handle_.id(), s.id());
}

GLint Program::location(const char* name) const {
    auto it = locations_.find(std::string_view(name));
    if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(id(), name)).first;
    return it->second;
}

void Program::set(const char* name, const glm::vec2& v) const {
    glProgramUniform2fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec3& v) const {
    glProgramUniform3fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::vec4& v) const {
    glProgramUniform4fv(id(), location(name), 1, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat4& v) const {
    glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* name, const glm::mat3& v) const {
    glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(v));
}

void Program::set(const char* name, std::span<const glm::mat3> v) const {
    glProgramUniformMatrix3fv(id(), location(name), static_cast<GLsizei>(v.size()), GL_FALSE, glm::value_ptr(v[0]));
}

void Program::set(const char* name, std::span<const int> v) const {
    glProgramUniform1iv(id(), location(name), static_cast<GLsizei>(v.size()), v.data());
}

void Program::set(const char* name, std::span<const glm::vec4> v) const {
    glProgramUniform4fv(id(), location(name), static_cast<GLsizei>(v.size()), glm::value_ptr(v.front()));
}

void Program::set(const char* name, std::span<const glm::mat4> v) const {
    glProgramUniformMatrix4fv(id(), location(name), static_cast<GLsizei>(v.size()), GL_FALSE, glm::value_ptr(v[0]));
}

}  // namespace speculum::gl
