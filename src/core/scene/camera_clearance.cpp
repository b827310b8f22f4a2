// The egg is a surface of revolution, so the distance from a point to it is the distance in the
// point's meridian plane from (ρ, y) to the profile curve (r(y), y).
#include "phonglab/core/scene/camera_clearance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "phonglab/core/model/egg.h"

namespace phonglab {
namespace {

constexpr double kEggFarthestPoint = 5.01;  // from the origin: max |(r(y), y)| = 5.0094, near the poles

double distance_to_egg(glm::dvec3 point) {
    glm::dvec2 p(std::hypot(point.x, point.z), point.y);
    constexpr int kChords = 512;  // over u ∈ [0, ½]: pole to pole
    double nearest = std::numeric_limits<double>::infinity();
    glm::dvec2 previous(0.0, -kEggHalfHeight);
    for (int k = 1; k <= kChords; ++k) {
        EggProfile profile = egg_profile(0.5 * k / kChords);
        glm::dvec2 next(std::abs(profile.f), profile.g);
        glm::dvec2 chord = next - previous;
        double along = std::clamp(glm::dot(p - previous, chord) / glm::dot(chord, chord), 0.0, 1.0);
        nearest = std::min(nearest, glm::length(previous + along * chord - p));
        previous = next;
    }
    bool inside = std::abs(p.y) < kEggHalfHeight && p.x < egg_radius_at(p.y);
    return inside ? -nearest : nearest;
}

}  // namespace

double distance_to_object(const ObjectSettings& object, glm::dvec3 point) {
    return object.shape == Shape::sphere ? glm::length(point) - object.radius : distance_to_egg(point);
}

bool camera_inside_object(const Scene& scene) {
    return distance_to_object(scene.object, scene.camera.eye) <= 0.0;
}

double near_plane_reach(const Camera& camera, double aspect) {
    double half = std::tan(camera.fovy_deg * std::numbers::pi / 360.0);
    return camera.near * std::sqrt(1.0 + half * half * (1.0 + aspect * aspect));
}

bool near_plane_clear(const Scene& scene, int width, int height) {
    const double aspect = static_cast<double>(width) / height;
    return distance_to_object(scene.object, scene.camera.eye) > near_plane_reach(scene.camera, aspect);
}

std::string near_plane_warning(const Scene& scene, int width, int height) {
    if (near_plane_clear(scene, width, height)) return {};
    const double distance = distance_to_object(scene.object, scene.camera.eye);
    char text[256];
    if (distance <= 0.0)
        std::snprintf(text, sizeof text, "the camera is inside the object (%.3g from its surface): nothing of "
                      "it is drawn", -distance);
    else
        std::snprintf(text, sizeof text, "the near plane reaches the object (the eye %.3g from its surface, "
                      "the near plane's corners %.3g from the eye): what lies nearer is clipped", distance,
                      near_plane_reach(scene.camera, static_cast<double>(width) / height));
    return text;
}

double closest_camera_distance(const Scene& scene, glm::dvec3 target, glm::dvec3 direction, double aspect) {
    const double clearance = 1.01 * near_plane_reach(scene.camera, aspect);
    auto clear = [&](double t) {
        return distance_to_object(scene.object, target + t * direction) >= clearance;
    };
    // Past the object's bounding sphere and the clearance every point is clear; step back towards
    // the target to the last blocked point, then bisect between it and the clear one beyond it.
    double bound = (scene.object.shape == Shape::sphere ? scene.object.radius : kEggFarthestPoint) +
                   glm::length(target) + clearance;
    constexpr int kSteps = 256;
    double blocked = -1.0;
    for (int k = kSteps; k >= 0; --k) {
        double t = bound * k / kSteps;
        if (!clear(t)) {
            blocked = t;
            break;
        }
    }
    if (blocked < 0.0) return 0.0;
    double free = std::min(bound, blocked + bound / kSteps);
    for (int k = 0; k < 40; ++k) {
        double middle = 0.5 * (blocked + free);
        (clear(middle) ? free : blocked) = middle;
    }
    return free;
}

// Every point of the egg lies within kEggFarthestPoint of the origin, every point of the sphere
// within its radius; both, since the viewer may switch shapes. Window depth is about 1 − near/d at
// distance d, so where near is a tiny share of the distance to the object its depths crowd against
// 1 (the cleared depth), and GL's 24-bit buffer, the reference's float one and the exact renderer
// part ways (measured: near 1e-6 at distance 15 drew 10263, 12048 and 12106 pixels). 2^-16 of the
// far side keeps 256 steps of a 24-bit buffer there, and 2.5 between depths 1 % apart.
double lowest_near_plane(const Scene& scene) {
    double bound = std::max(kEggFarthestPoint, scene.object.radius);
    double far_side = std::min(glm::length(scene.camera.eye) + bound, scene.camera.far);
    return std::ldexp(far_side, -16);
}

}  // namespace phonglab
