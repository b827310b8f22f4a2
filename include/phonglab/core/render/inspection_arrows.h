// The vectors of the lighting equation at an inspected point, as arrows the viewer draws there:
// N, V, and for one light L and R (the Phong model) or H (the fixed-function model), each the
// direction the equation uses, in world space.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/render/pixel_inspection.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

struct Arrow {
    std::string name;        // "N", "L", "V", "R", "H"
    const char* colour_name; // as the on-screen text lists it: "cyan"
    glm::dvec3 colour{1.0};
    glm::dvec3 from{0.0};       // the surface point, world space
    glm::dvec3 direction{0.0};  // unit, world space; zero where the equation's vector is undefined
};

// N: the normal as drawn; V: towards the eye (Phong), or the fixed-function model's infinite
// viewer, the eye space's +z; L: towards light `light`; R = 2(N·L)N − L; H = normalize(L + V). The
// directions are those phong_light_terms and fixed_function_light_terms use (lighting.cpp), carried
// back from eye space by the view's rotation. `light` out of range: N and V only.
std::vector<Arrow> inspection_arrows(const Scene& scene, const PixelInspection& inspection, int light);

// A length that looks the same on screen wherever the point is: a fifth of its distance from the eye.
double arrow_length(const Scene& scene, glm::dvec3 point);

// An arrow as line segments (two points each): the shaft `length` long and a head of four strokes
// a quarter as long, in two planes through the shaft, so that it reads from any side.
std::vector<glm::vec3> arrow_lines(const Arrow& arrow, double length);

}  // namespace phonglab
