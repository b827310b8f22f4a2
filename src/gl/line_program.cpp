#include "phonglab/gl/line_program.h"

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_api.h"
#include "gl/shader_program.h"
#include "shaders/line_frag.h"
#include "shaders/line_vert.h"

namespace phonglab::gl {

LineProgram::LineProgram() {
    program_ =
        link_program("lines", shader_source({}, {line_vert_source}), shader_source({}, {line_frag_source}));
    model_view_projection_ = uniform_location(program_, "model_view_projection");
    colour_ = uniform_location(program_, "colour");
}

LineProgram::~LineProgram() {
    glDeleteProgram(program_);
}

void LineProgram::use(const glm::dmat4& model_view_projection, glm::dvec3 colour) const {
    glUseProgram(program_);
    glUniformMatrix4fv(model_view_projection_, 1, GL_FALSE, glm::value_ptr(glm::mat4(model_view_projection)));
    set_vec3(colour_, colour);
}

}  // namespace phonglab::gl
