// The ground truth: the scene's object ray-cast as the analytic surface in double precision, each ray's
// hit lit with the exact normal through shade() — no mesh, no interpolation (docs/lab-tasks.md); one
// ray per pixel centre, or K averaged over the pixel (docs/antialiasing.md).
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// The egg as a surface of revolution about y. On [0, ½] g(u) = 160·w² − 5 with w = u(1 − u) rises
// monotonically, so w(y) = sqrt((y + 5) / 160) and the radius |f(u)| = 45·w·(1 − w)·sqrt(1 − 4w) are
// closed forms in y. r(y) is strictly concave on [−5, 5], so the egg is convex.
inline constexpr double kEggHalfHeight = 5.0;
inline constexpr double kEggBoundingRadius = 3.64;  // above max r(y) = 3.633229…, at y ≈ −1.153

double egg_radius_at(double y);                  // r(y) for y ∈ [−5, 5], 0 at both poles
double egg_u_at(double y);                       // the u ∈ [0, ½] with g(u) = y
glm::dvec3 egg_implicit_gradient(glm::dvec3 p);  // ∇(x² + z² − r(y)²): outward, finite at the poles too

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
std::optional<SurfaceHit> intersect_object(const Ray& ray, const ObjectSettings& object);

// The world-space ray through the centre of pixel (x, row), row 0 at the top, limited to the view
// volume: t = 1 on the near plane, t = far / near on the far plane.
Ray pixel_ray(const FrameSetup& frame, int width, int height, int x, int row);

// How far pixel centres lie from the exact silhouette, for render_error: rings of 32 rays around the
// centre, the radius bisected to 1/64 pixel between the floor and 8 pixels (farther reads as 8).
OutlineDistance exact_outline_distance(const Scene& scene, int width, int height);

// What render_exact takes as scene.samples: a square K = k × k rays per pixel, k = 1 … 16.
inline constexpr const char* kExactSamplesRule =
    "the exact backend takes a square number of rays per pixel: 1, 4, 9, 16, ... 256 (k x k, k = 1 ... 16)";
bool exact_samples_valid(int samples);

// The object only: overlays (light markers, normal lines) are no part of the ground truth, and the
// tessellation is ignored. RGBA, top row first. scene.samples = 1: one ray through each pixel centre,
// alpha 255 where it hits, 0 on the background — the point-sampled truth. K = k × k > 1: the pixel cut
// into k × k cells, one ray through a jittered point of each (a fixed hash of pixel and cell, so the
// same image every run), averaged — the area-sampled truth: alpha the share of rays that hit
// (× 255), colour the mean over all K rays of the hit's clamped colour or the background's, as a
// multisample resolve averages samples. Averaged in double, rounded once to 8 bits.
// Throws std::invalid_argument for a size that is not positive or a K that is no such square.
Image render_exact(const Scene& scene, int width, int height);

}  // namespace phonglab
