// Back faces left out: GL's own test, and the runs of triangles gl::Renderer culls by before it.
// Public so that the bench's comparison renderers cull as gl::Renderer does; needs a current GL 3.3
// core context in which GL is loaded (a gl::Renderer made in it).
#pragma once

#include <cstddef>

#include "phonglab/core/model/mesh.h"

namespace phonglab::gl {

// GL's back-face test on or off; the meshes are wound counter-clockwise seen from outside.
void cull_back_faces(bool on);

// The runs of triangles gl::Renderer culls by for `mesh` (triangle_clusters.h).
std::size_t cluster_size(const Mesh& mesh);

}  // namespace phonglab::gl
