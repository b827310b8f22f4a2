// The surface itself, met along a view ray by Newton steps: the surface shading rate (a fragment's
// point on the mesh moved onto the true surface) and the ray-cast object (no mesh), each with the
// exact normal there. shaders/surface.glsl is the twin, name for name (docs/surface.md).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phonglab/core/scene/scene.h"

namespace phonglab {

// Newton stops once a step moves the point by at most this share of its distance from the eye (float
// keeps 2⁻²³ of it), or after kMaxSurfaceSteps (kMaxRayCastSteps) evaluations.
inline constexpr double kSurfaceStepTolerance = 1.0 / 1048576.0;  // 2⁻²⁰
inline constexpr int kMaxSurfaceSteps = 16;
inline constexpr int kMaxRayCastSteps = 32;  // from the bounding sphere: a grazing ray halves its distance a step

// The surface as F(p) = 0 in object space, F < 0 inside: x² + z² − r²(y) for the egg, |p|² − R² for
// the sphere. F is convex along every line, which is what makes the steps below safe.
struct SurfaceSample {
    double value;
    glm::dvec3 gradient;  // ∇F: outward, finite at the egg's poles
};
SurfaceSample surface_sample(const ObjectSettings& object, glm::dvec3 p);

struct SurfacePoint {
    glm::dvec3 position;  // eye space, on the view ray through the mesh's point
    glm::dvec3 normal;    // eye space, unit: the outward normal, or for raw egg normals the seed's sign
    int steps;            // F evaluations spent
    bool on_surface;      // false where the ray misses the surface (a mesh point float put outside)
};

// From the mesh's point (in eye space, and in object space as the mesh has it; the eye is outside the
// object), the ray's entry into the object: Newton on F along the ray, measured from the mesh's point,
// restarted from the eye where a step would head for the back of the object.
SurfacePoint step_onto_surface(const ObjectSettings& object, const glm::dmat4& view, glm::dvec3 mesh_point_eye,
                               glm::dvec3 mesh_point);

// The ray-cast object's hit: the eye ray through a point (eye space, and object space: the proxy's)
// met with the surface by Newton steps from where it enters the object's bounding sphere, each landing
// short of the first root (F is convex along the ray); on_surface false where the ray misses.
SurfacePoint cast_onto_surface(const ObjectSettings& object, const glm::dmat4& view, glm::dvec3 point_eye,
                               glm::dvec3 point);

}  // namespace phonglab
