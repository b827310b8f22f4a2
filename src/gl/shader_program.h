// Compiling and linking GLSL programs with their info logs; the sources come from shaders/, embedded.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gl/gl_api.h"

namespace phonglab::gl {

// Attribute locations, named once here and handed to every shader as #defines.
inline constexpr GLuint kPositionLocation = 0;
inline constexpr GLuint kNormalLocation = 1;

// "#version 330 core" (GLSL ES 3.00 and its precision in the web build), the attribute locations and `defines`, then each part in order.
std::string shader_source(const std::vector<std::string>& defines, const std::vector<const char*>& parts);

// Throws GlError with the stage, `name` and the info log when compiling or linking fails.
GLuint link_program(const char* name, const std::string& vertex_source, const std::string& fragment_source);

GLint uniform_location(GLuint program, const std::string& name);  // -1 when GL optimised it away

void set_vec3(GLint location, glm::dvec3 v);  // as GL's float vec3

}  // namespace phonglab::gl
