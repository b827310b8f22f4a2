// Line overlays: normal lines of a mesh and the wire sphere that marks a light (GL_LINES pairs).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/model/mesh.h"

namespace phonglab {

// Two points per vertex, in vertex order: the vertex and vertex + length·normal (lab task 5.0).
std::vector<glm::vec3> normal_lines(const Mesh& mesh, float length);

inline constexpr double kMarkerRadius = 0.5;
// The viewer's ring around the selected light's marker, facing the eye (world units).
inline constexpr double kSelectedRingRadius = 1.8 * kMarkerRadius;
inline constexpr int kMarkerSlices = 6;
inline constexpr int kMarkerStacks = 5;

// gluSphere(radius, slices, stacks) drawn with GLU_LINE around the origin: the circles of latitude,
// then the meridians, each strip split into GL_LINES segment pairs. Arguments as build_sphere_mesh.
std::vector<glm::vec3> wire_sphere_lines(double radius, int slices, int stacks);

}  // namespace phonglab
