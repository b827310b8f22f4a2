// The unlit program. One of the pieces gl::Renderer draws its frame with, public so that the bench's
// comparison renderers are built from the same code; needs a current GL 3.3 core context in which
// GL is loaded (a gl::Renderer made in it).
#pragma once

#include <glm/glm.hpp>

namespace phonglab::gl {

// The unlit program: lines in one colour (normals, markers), or the object in one colour.
class LineProgram {
public:
    LineProgram();
    ~LineProgram();
    LineProgram(const LineProgram&) = delete;
    LineProgram& operator=(const LineProgram&) = delete;
    void use(const glm::dmat4& model_view_projection, glm::dvec3 colour) const;

private:
    unsigned program_ = 0;
    int model_view_projection_ = -1, colour_ = -1;
};

}  // namespace phonglab::gl
