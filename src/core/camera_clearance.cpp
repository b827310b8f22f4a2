// The egg is a surface of revolution, so the distance from a point to it is the distance in the
// point's meridian plane from (ρ, y) to the profile curve (r(y), y).
#include "phonglab/core/camera_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "phonglab/core/egg.h"
#include "phonglab/core/exact_renderer.h"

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

}  // namespace phonglab
