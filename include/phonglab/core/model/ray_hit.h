// Where a ray first enters the egg or the sphere, in double precision: the analytic surfaces that the
// exact renderer casts rays at, and that the auto tessellation measures the mesh against.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "phonglab/core/model/mesh.h"

namespace phonglab {

// Points t ∈ [t_min, t_max] along origin + t·direction.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double t_min = 0.0;
    double t_max = 1e300;
};

// Where a ray first enters the object (world space; the model matrix is the identity).
struct SurfaceHit {
    double t = 0.0;
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};   // what the mesh's vertices carry there: fixed, raw (maybe zero) or the sphere's
    double u = 0.0, v = 0.0;  // the egg's parameters of the point (u ≤ ½ where z ≤ 0, as X(u, v) puts it)
};

// The first point of the ray inside [t_min, t_max] where it enters the solid; none where it misses,
// or where it starts inside (the front surface is clipped away, and back faces are culled).
std::optional<SurfaceHit> intersect_egg(const Ray& ray, NormalMode normals);
std::optional<SurfaceHit> intersect_sphere(const Ray& ray, double radius);

}  // namespace phonglab
