// The auto tessellation's shading prediction: the mean shading error at pixel samples (rays through a
// jittered grid of the image meet the exact surface; the N-mesh's triangle on the same ray is
// interpolated as GL does). Private to auto_tessellation.cpp and its predictors.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "phonglab/core/model/lighting.h"
#include "phonglab/core/model/ray_hit.h"
#include "phonglab/core/scene/scene.h"
#include "core/render/tessellation_view.h"

namespace phonglab::tessellation {

// A pixel sample: the eye-space ray through a point of the image and what the exact image shows there.
struct PixelSample {
    glm::dvec3 direction;  // eye space, z = −1
    double u, v;           // the exact surface point the ray meets
    glm::dvec3 colour;     // shade() there, with the normal the mesh's vertices would carry
};

// Rays through a grid over the part of the image the egg can cover: at most kGrid × kGrid, jittered
// (R2 jitter: even in every cell, never on a lattice the mesh could alias with) or at the pixel
// centres themselves. Each sample stands for the same number of pixels, so their mean is the image's
// mean over what the camera sees, close-ups and narrow fields of view included.
constexpr int kGrid = 32;

class ShadingProbe {
public:
    ShadingProbe(const Scene& scene, int width, int height);

    // Whether the egg's part of the image spans at most kGrid pixels each way, so that the samples
    // are its pixel centres themselves: few, where the egg is small.
    bool at_pixel_centres() const { return at_pixel_centres_; }

    // Mean |mesh − exact| per channel over the samples, in 1/255 units: on each sample's ray, the
    // N-mesh's triangle there interpolated as GL does (per fragment the position and the normal,
    // renormalised by shade(); per vertex the corners' colours).
    double mean_error(int n) const;

private:
    // X(u, v) = o + t·d by Newton's method from `start`: accepted when it converges to a point inside
    // the parameter square, within [t_min, t_max], where the surface faces the ray — on the convex egg
    // that is the ray's entry point.
    static std::optional<glm::dvec2> newton_entry(const Ray& ray, glm::dvec2 start);

    // Where along one axis of the image the samples go: over the egg's projected bounding box only,
    // at every pixel centre when it spans at most kGrid pixels (a small egg is then sampled where the
    // image is), else at kGrid jittered points.
    struct Span {
        double lo = 0.0, step = 1.0;
        int count = 0;
        bool centres = true;
        double at(int index, double jitter) const {
            return lo + step * (index + (centres ? 0.5 : std::fmod(0.5 + jitter, 1.0)));
        }
    };

    Span span_of(int axis, int pixels) const;

    struct Vertex {
        glm::dvec3 position, normal, colour;
    };

    Vertex vertex(int i, int j, int n) const;

    // The cell (i, j)–(i + 1, j + 1) of the N-grid holding the sample, split along a–c as egg_mesh.cpp
    // does, or one triangle where a row is a pole (even N: rows 0, N/2 and N); of its triangles the
    // one the ray passes through (or comes closest to), interpolated at the ray's point.
    // The mesh's colour where the ray meets the cell's triangle that it passes through (or comes
    // closest to: `inside` is the smallest barycentric weight, ≥ 0 inside).
    struct MeshHit {
        double inside = -std::numeric_limits<double>::infinity();
        glm::dvec3 colour{0.0};
    };

    void try_cell(const PixelSample& sample, int i, int j, int n, MeshHit& best) const;

    // The cell (i, j)–(i + 1, j + 1) of the N-grid holding the sample's exact point, split along a–c
    // as egg_mesh.cpp does, or one triangle where a row is a pole (even N: rows 0, N/2 and N). Near
    // the cell's edges the ray may meet a neighbour instead (the mesh lies inside the surface): then
    // the 8 around it, across the seams too — X(u, v) for v beyond 1 is X(1 − u, v − 1). Where the
    // neighbour's colour differs sharply (raw normals flip across the seam) that is the error.
    double error_at(const PixelSample& sample, int n) const;

    glm::dvec3 colour(glm::dvec3 position, glm::dvec3 normal) const;
    bool per_vertex() const { return scene_.lighting.shading == ShadingRate::vertex; }

    const Scene& scene_;
    View view_;
    glm::dmat3 normal_matrix_;
    std::vector<PointLight> lights_;
    std::vector<PixelSample> samples_;
    bool at_pixel_centres_ = false;
};

}  // namespace phonglab::tessellation
