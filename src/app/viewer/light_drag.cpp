#include "phonglab/app/viewer/light_drag.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace phonglab::app {
namespace {

struct Ray {
    glm::dvec3 origin, direction;  // direction of unit length
};

// The ray from the eye through a window point: the inverse of the projection and the view, taken
// apart (the view is a rotation and a shift, so its inverse rotation is its transpose).
Ray cursor_ray(const WindowView& view, glm::dvec2 at) {
    glm::dmat4 projection = projection_matrix(view.camera, view.size.x, view.size.y);
    glm::dvec2 ndc(2.0 * at.x / view.size.x - 1.0, 1.0 - 2.0 * at.y / view.size.y);
    glm::dvec3 in_eye(ndc.x / projection[0][0], ndc.y / projection[1][1], -1.0);
    glm::dmat3 to_world = glm::transpose(glm::dmat3(view_matrix(view.camera)));
    return {view.camera.eye, glm::normalize(to_world * in_eye)};
}

// Where the ray meets the sphere of `radius` about the origin, the near or the far crossing
// ahead of the eye (the far one where the eye is inside); none where it passes by.
std::optional<glm::dvec3> sphere_hit(const Ray& ray, double radius, bool far_side) {
    double b = glm::dot(ray.origin, ray.direction);
    double c = glm::dot(ray.origin, ray.origin) - radius * radius;
    double discriminant = b * b - c;
    if (discriminant < 0.0) return std::nullopt;
    double root = std::sqrt(discriminant);
    double t = far_side || -b - root < 0.0 ? -b + root : -b - root;
    if (t < 0.0) return std::nullopt;
    return ray.origin + t * ray.direction;
}

// The point of the sphere's outline, as the eye sees it, in the plane of the eye, the centre and
// the ray: the outline is the circle where the lines from the eye touch the sphere. None for a ray
// straight away from the centre, which names no direction on the outline.
std::optional<glm::dvec3> rim_point(const Ray& ray, double radius) {
    double distance = glm::length(ray.origin);
    glm::dvec3 towards_eye = ray.origin / distance;
    glm::dvec3 across = ray.direction - glm::dot(ray.direction, towards_eye) * towards_eye;
    if (glm::length(across) < 1e-12) return std::nullopt;
    double cos_angle = radius / distance;  // the angle at the centre between the eye and the rim
    return radius *
           (cos_angle * towards_eye + std::sqrt(1.0 - cos_angle * cos_angle) * glm::normalize(across));
}

}  // namespace

std::optional<glm::dvec2> light_on_window(const WindowView& view, const Orbit& light) {
    glm::dvec4 clip = projection_matrix(view.camera, view.size.x, view.size.y) * view_matrix(view.camera) *
                      glm::dvec4(orbit_offset(light), 1.0);
    if (clip.w <= 1e-12) return std::nullopt;
    glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return glm::dvec2((ndc.x + 1.0) / 2.0 * view.size.x, (1.0 - ndc.y) / 2.0 * view.size.y);
}

bool on_far_side(const Camera& camera, const Orbit& light) {
    return glm::dot(orbit_offset(light), camera.eye) < light.radius * light.radius;
}

bool on_outline(const Camera& camera, const Orbit& light) {
    double eye = glm::length(camera.eye);
    return eye > light.radius &&
           std::abs(glm::dot(orbit_offset(light), camera.eye) - light.radius * light.radius) <= 1e-9 * light.radius * eye;
}

LightGrab grab_light(const WindowView& view, const Orbit& light, glm::dvec2 cursor) {
    std::optional<glm::dvec2> marker = light_on_window(view, light);
    return {marker ? *marker - cursor : glm::dvec2(0.0), on_far_side(view.camera, light)};
}

Orbit light_under_cursor(const WindowView& view, const Orbit& light, const LightGrab& grab,
                         glm::dvec2 cursor) {
    if (view.size.x <= 0 || view.size.y <= 0) return light;
    Ray ray = cursor_ray(view, cursor + grab.offset);
    // A miss needs the eye outside the sphere: from inside every ray meets it ahead.
    std::optional<glm::dvec3> at = sphere_hit(ray, light.radius, grab.far_side);
    if (!at) at = rim_point(ray, light.radius);
    if (!at) return light;
    Orbit moved = orbit_from_offset(*at);
    moved.radius = light.radius;
    return moved;
}

double camera_drag_sense(const Orbit& camera) {
    return cos_sin_deg(camera.phi_deg).cos < 0.0 ? -1.0 : 1.0;
}

}  // namespace phonglab::app
