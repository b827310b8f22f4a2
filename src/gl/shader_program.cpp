#include "gl/shader_program.h"

#include <glm/gtc/type_ptr.hpp>

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {
namespace {

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    is_program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    is_program ? glGetProgramInfoLog(object, length, nullptr, log.data())
               : glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

GLuint compile(const char* name, GLenum stage, const std::string& source) {
    GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log = info_log(shader, false);
        glDeleteShader(shader);
        throw GlError(std::string("cannot compile the ") + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                      " shader of '" + name + "':\n" + log);
    }
    return shader;
}

}  // namespace

std::string shader_source(const std::vector<std::string>& defines, const std::vector<const char*>& parts) {
#if PHONGLAB_GLES
    // GLSL ES 3.00 (WebGL 2): the same sources; ES has no default float precision in the fragment
    // stage, and highp is the desktop's 32-bit float.
    std::string source = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
    std::string source = "#version 330 core\n";
#endif
    source += "#define POSITION_LOCATION " + std::to_string(kPositionLocation) + "\n";
    source += "#define NORMAL_LOCATION " + std::to_string(kNormalLocation) + "\n";
    for (const std::string& define : defines) source += "#define " + define + "\n";
    for (const char* part : parts) source += part;
    return source;
}

GLuint link_program(const char* name, const std::string& vertex_source, const std::string& fragment_source) {
    GLuint vertex = compile(name, GL_VERTEX_SHADER, vertex_source);
    GLuint fragment = 0;
    try {
        fragment = compile(name, GL_FRAGMENT_SHADER, fragment_source);
    } catch (...) {
        glDeleteShader(vertex);
        throw;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);  // flagged; freed with the program
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log = info_log(program, true);
        glDeleteProgram(program);
        throw GlError(std::string("cannot link the program '") + name + "':\n" + log);
    }
    return program;
}

GLint uniform_location(GLuint program, const std::string& name) { return glGetUniformLocation(program, name.c_str()); }

void set_vec3(GLint location, glm::dvec3 v) {
    glUniform3fv(location, 1, glm::value_ptr(glm::vec3(v)));
}

}  // namespace phonglab::gl
