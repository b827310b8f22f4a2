// One pixel of a scene taken apart: the surface point it sees, the lighting equation's terms there,
// and the colour they make, as the CPU reference draws it (the `inspect` command, docs/lab-tasks.md).
#pragma once

#include <array>
#include <optional>

#include <glm/vec3.hpp>

#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/model/lighting.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// A corner of the triangle under the pixel, as per-vertex (Gouraud) shading lights it.
struct InspectedVertex {
    glm::dvec3 world_position{0.0};
    ShadeTerms terms;     // at the vertex, in eye space; terms.colour is the vertex colour
    double weight = 0.0;  // its perspective-correct barycentric weight at the pixel centre
};

// The surface rate's point: the mesh's point moved along the view ray onto the true surface.
struct InspectedSurfacePoint {
    glm::dvec3 world_position{0.0};
    glm::dvec3 world_normal{0.0};  // unit, as shaded (raw egg normals keep the seed's sign)
    int steps = 0;                 // Newton's evaluations of the surface
    bool on_surface = true;        // false: the ray misses the surface, the last step's point is shaded
};

struct PixelInspection {
    int x = 0, row = 0;                  // the pixel, row 0 at the top
    glm::dvec3 world_position{0.0};      // the mesh point at the pixel centre (interpolated)
    glm::dvec3 eye_position{0.0};        // the same in eye space
    glm::dvec3 drawn_normal{0.0};        // world space, unit: the mesh's normal, interpolated
    std::optional<SurfaceHit> exact;     // the pixel-centre ray's hit on the analytic surface
    glm::dvec3 exact_normal{0.0};        // world, unit: the surface's true normal at that hit
    glm::dvec3 exact_colour{0.0};        // shade() at the hit with its normal as drawn (render_exact's)
    std::vector<glm::dvec3> light_world_positions;
    // Per fragment: the terms at the point. Per vertex: base and each light's contribution are the
    // weighted sums of the vertices' (the other fields of a light are left at zero), and colour is
    // the interpolated vertex colour; base plus the contributions, clamped, is that colour wherever
    // no vertex colour was clamped.
    ShadeTerms terms;
    bool per_vertex = false;
    std::optional<InspectedSurfacePoint> surface;  // the surface rate only: where the terms are taken
    std::array<InspectedVertex, 3> vertices{};  // per vertex only
};

// The pixel (x, row) of a width×height image of the scene's object, one sample at its centre, the
// object's mesh rasterized as the reference rasterizes it (nearest front face, GL's fill rule); none
// where the pixel sees only the background. Overlays are not drawn. Throws std::invalid_argument for
// a pixel outside the image.
std::optional<PixelInspection> inspect_pixel(const Scene& scene, int width, int height, int x, int row);

}  // namespace phonglab
