#include "phonglab/core/render/inspection_arrows.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace phonglab {
namespace {

glm::dvec3 unit_or_zero(glm::dvec3 v) {
    double length = glm::length(v);
    return length > 0.0 ? v / length : glm::dvec3(0.0);
}

// Any unit vector perpendicular to the unit `d`.
glm::dvec3 perpendicular(glm::dvec3 d) {
    glm::dvec3 other = std::abs(d.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    return glm::normalize(glm::cross(d, other));
}

}  // namespace

std::vector<Arrow> inspection_arrows(const Scene& scene, const PixelInspection& in, int light) {
    const glm::dvec3 p = in.world_position;
    const glm::dvec3 n = unit_or_zero(in.drawn_normal);
    bool phong = scene.lighting.model.model == LightingModel::phong;
    // The fixed-function model's viewer is at infinity along the eye space's +z: the world's
    // direction from the target back to the eye.
    glm::dvec3 v = phong ? unit_or_zero(scene.camera.eye - p) : unit_or_zero(scene.camera.eye - scene.camera.target);
    std::vector<Arrow> arrows{{"N", "cyan", {0.0, 1.0, 1.0}, p, n}, {"V", "white", {1.0, 1.0, 1.0}, p, v}};
    if (light < 0 || light >= static_cast<int>(in.light_world_positions.size())) return arrows;
    glm::dvec3 l = unit_or_zero(in.light_world_positions[static_cast<std::size_t>(light)] - p);
    arrows.push_back({"L", "orange", {1.0, 0.45, 0.0}, p, l});
    if (phong)
        arrows.push_back({"R", "magenta", {1.0, 0.25, 1.0}, p, 2.0 * glm::dot(n, l) * n - l});
    else
        arrows.push_back({"H", "magenta", {1.0, 0.25, 1.0}, p, unit_or_zero(l + v)});
    return arrows;
}

double arrow_length(const Scene& scene, glm::dvec3 point) {
    return 0.2 * glm::length(scene.camera.eye - point);
}

std::vector<glm::vec3> arrow_lines(const Arrow& arrow, double length) {
    if (arrow.direction == glm::dvec3(0.0)) return {};
    glm::dvec3 tip = arrow.from + length * arrow.direction;
    glm::dvec3 side = perpendicular(arrow.direction);
    glm::dvec3 other = glm::cross(arrow.direction, side);
    double head = 0.25 * length;
    std::vector<glm::vec3> lines{glm::vec3(arrow.from), glm::vec3(tip)};
    for (glm::dvec3 across : {side, -side, other, -other}) {
        lines.push_back(glm::vec3(tip));
        lines.push_back(glm::vec3(tip + head * (0.5 * across - arrow.direction)));
    }
    return lines;
}

}  // namespace phonglab
