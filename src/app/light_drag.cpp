#include "phonglab/app/light_drag.h"

#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace phonglab::app {
namespace {

struct ScreenAxes {
    glm::dvec3 right, up;  // world directions of the window's x and (upwards) y
};

ScreenAxes screen_axes(const glm::dmat4& view) {  // the rows of the view's rotation
    return {{view[0][0], view[1][0], view[2][0]}, {view[0][1], view[1][1], view[2][1]}};
}

// v turned by `degrees` about the unit vector `axis`, right-handed (Rodrigues' formula).
glm::dvec3 turned(glm::dvec3 v, glm::dvec3 axis, double degrees) {
    CosSinDeg t = cos_sin_deg(degrees);
    return v * t.cos + glm::cross(axis, v) * t.sin + axis * glm::dot(axis, v) * (1.0 - t.cos);
}

// Where a world point appears on screen (x right, y up, in focal lengths); none behind the eye.
std::optional<glm::dvec2> on_screen(const glm::dmat4& view, glm::dvec3 point) {
    glm::dvec4 eye = view * glm::dvec4(point, 1.0);
    if (eye.z > -1e-9) return std::nullopt;
    return glm::dvec2(eye.x, eye.y) / -eye.z;
}

}  // namespace

glm::dvec2 light_drag_sense(const Camera& camera, const Orbit& light) {
    glm::dmat4 view = view_matrix(camera);
    ScreenAxes axes = screen_axes(view);
    glm::dvec3 at = orbit_offset(light);
    std::optional<glm::dvec2> now = on_screen(view, at);
    // A degree about each axis: about up the orbit's near side goes right, about right it goes down.
    std::optional<glm::dvec2> after_right = on_screen(view, turned(at, axes.up, 1.0));
    std::optional<glm::dvec2> after_down = on_screen(view, turned(at, axes.right, 1.0));
    glm::dvec2 sense(1.0);  // behind the eye, or on the outline where it does not move: the lab's way
    if (now && after_right && after_right->x < now->x) sense.x = -1.0;
    if (now && after_down && after_down->y > now->y) sense.y = -1.0;
    return sense;
}

Orbit light_dragged(const Camera& camera, const Orbit& light, glm::dvec2 delta, glm::dvec2 sense,
                    double pix2angle_deg) {
    ScreenAxes axes = screen_axes(view_matrix(camera));
    glm::dvec3 at = orbit_offset(light);
    at = turned(at, axes.up, sense.x * delta.x * pix2angle_deg);
    at = turned(at, axes.right, sense.y * delta.y * pix2angle_deg);
    Orbit moved = orbit_from_offset(at);
    moved.radius = light.radius;  // a turn keeps it; the rounding of the turn should not creep in
    return moved;
}

double camera_drag_sense(const Orbit& camera) {
    return cos_sin_deg(camera.phi_deg).cos < 0.0 ? -1.0 : 1.0;
}

}  // namespace phonglab::app
