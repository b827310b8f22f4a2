// The edges of a mesh that two front-facing triangles share, for the conformant level of the match
// (reference_renderer.h): a sample on such an edge is covered by one of the two in any conformant
// rasterizer, never by neither.
#pragma once

#include <array>
#include <vector>

#include <glm/vec4.hpp>

#include "phonglab/core/model/mesh.h"

namespace phonglab {

// Per triangle, which of its edges (vertex k to k + 1) another front-facing triangle shares, by
// position (the seam's vertices are duplicated): the edges a conformant rasterizer cannot leave open.
// `clip` holds each vertex's clip-space position; a triangle with a vertex behind the eye shares none.
std::vector<std::array<bool, 3>> shared_edges(const Mesh& mesh, const std::vector<glm::dvec4>& clip, int width,
                                             int height);

}  // namespace phonglab
