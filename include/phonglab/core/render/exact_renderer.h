// The ground truth: the scene's object ray-cast as the analytic surface in double precision, each ray's
// hit lit with the exact normal through shade() — no mesh, no interpolation (docs/lab-tasks.md); one
// ray per pixel centre, or K averaged over the pixel (docs/antialiasing.md).
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/model/ray_hit.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// The first hit of the scene's object: intersect_egg or intersect_sphere (ray_hit.h).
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
std::vector<int> exact_sample_counts();  // 1, 4, 9, ... 256, for offers_samples (sample_counts.h)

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
