// The CPU reference: draws a scene the way GL does, through the same lighting functions as the
// shaders, so that a GPU image can be checked pixel by pixel (docs/image-match.md).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/sparse_layer.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

struct ReferenceRender {
    Image image;  // RGBA, top row first; alpha 255 where covered, 0 where background
    // The other outcomes GL allows, each the image's own pixel where there is no other (resolve_ties in
    // image_compare.h takes, per pixel, the one nearest the GPU's). The exact level: one, each tie
    // decided the other way. The conformant level: that, a third outcome where a sample has one
    // (a line's tie over an edge's), and the snapped layer: the colours and depth interpolated from
    // each triangle's vertices rounded to the 2^-subpixel_bits grid, coverage unchanged.
    std::vector<Image> alternatives;
    std::vector<float> depth;  // window-space depth in [0, 1] per pixel, top row first; 1 where background
    // The conformant level at one sample: each line drawn, for judging the GPU's lines as lines
    // (line_record.h; add_line_check). Empty elsewhere.
    std::vector<LineRecord> lines;

    std::size_t depth_ties() const;   // pixels where the first alternative differs from the image
    std::size_t free_pixels() const;  // pixels where any alternative differs from the image
};

// GL's rules: pixel centres at (x + ½, y + ½), llvmpipe's fill rule (rasterizer.h), vertices snapped to
// the 1/256-pixel grid, perspective-correct interpolation, a depth test (GL_LESS), back faces culled,
// the shading rate of the scene; markers and normal lines as 1-pixel lines. An "auto" tessellation is
// resolved for width×height, as the GL renderer resolves it.
ReferenceRender render_reference(const Scene& scene, int width, int height);

// The same with the object's mesh given (a test flips one normal and shows the image check notices).
ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height);

// The same at the given sample positions (in [0, 1)², y up) instead of sample_pattern.h's for
// scene.samples (a test moves one and shows the image check notices).
ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                 const std::vector<glm::dvec2>& sample_positions);

// The conformant level of the match (docs/image-match.md): what any conformant GL may draw otherwise
// than the reference is marked as a tie, its other outcomes in `alternatives`, beside the exact level's
// ties. Triangles: every sample within conformant_edge_latitude(subpixel_bits) of an edge (GL 4.6
// §14.6.1 leaves the subpixel precision to the implementation, at least 4 bits: §14.6), and every
// colour as the attribute planes of the vertices snapped to that precision give it. Lines: every
// pixel their ends moved by kConformantLineLatitude draw or leave (§14.5.1's latitude), their depth
// test a tie where the depths drawn within a pixel of them span it. Every other pixel is the exact
// level's.
struct Conformance {
    int subpixel_bits = 4;  // the context's GL_SUBPIXEL_BITS; 4, the least GL allows, holds for any context
};
inline constexpr double kConformantLineLatitude = 1.0;  // pixels, in x and in y
inline constexpr int kLeastSubpixelBits = 4;

ReferenceRender render_reference(const Scene& scene, int width, int height, const Conformance& conformance);
ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                 const std::vector<glm::dvec2>& sample_positions,
                                 const std::optional<Conformance>& conformance);

// The same render with its other outcomes as their differences from the image (sparse_layer.h) and
// no depth: what `phonglab render` writes, in a few bytes a pixel fewer per layer (docs/memory.md).
struct SparseReferenceRender {
    Image image;
    std::vector<SparseLayer> alternatives;  // as ReferenceRender's
    std::vector<LineRecord> lines;          // as ReferenceRender's
};
SparseReferenceRender render_reference_sparse(const Scene& scene, int width, int height,
                                              const std::optional<Conformance>& conformance);

// A test's stand-in for a GPU that sets up its attribute planes from window coordinates snapped to
// 2^-subpixel_bits px (SwiftShader at 4): the exact level's image with every triangle's varyings and
// depth interpolated from its vertices rounded to that grid, coverage unchanged.
ReferenceRender render_with_snapped_interpolation(const Scene& scene, int width, int height, int subpixel_bits);

}  // namespace phonglab
