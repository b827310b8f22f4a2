// What GL leaves free, kept apart from the rasterizer's pipeline (rasterizer.h): the coverage ties of
// the exact level (a float pipeline's vertex placements that snap or set up otherwise) and the
// conformant level's latitudes (any conformant rasterizer, docs/image-match.md), as the state that
// asks for them (TieState, RasterState::ties) and what a fragment reports (FragmentTies).
#pragma once

#include <array>

#include "core/raster/varyings.h"

namespace phonglab {

// Whether a line covers a pixel (a sample) for every placement of its ends within kLineTieDistance
// of where the reference puts them (none), or only for some: drawn here but not by some (drawn),
// drawn by some but not here (undrawn). Triangles' fragments are none, except with triangle ties
// (TieState), where the same holds for the placements of their vertices within
// kTriangleTieDistance.
enum class CoverageTie { none, drawn, undrawn };

// How far (window pixels, each axis) a line's ends may lie from the reference's double-precision
// ends in the GPU's float pipeline (vertex shader, perspective division, viewport, line setup):
// 8 float ulps of a window coordinate below 1024 px. How it was measured:
// docs/image-match.md#ties-where-gl-allows-either-outcome.
inline constexpr double kLineTieDistance = 1.0 / 2048.0;

// How far (window pixels, each axis) a triangle's vertices may lie from the reference's double-
// precision ones in the GPU's float vertex stage (the vertex shader's two float matrix products, the
// perspective division and the viewport): a vertex within it of a 1/256-pixel rounding boundary may
// snap either way. The measurement: docs/image-match.md#ties-where-gl-allows-either-outcome.
inline constexpr double kTriangleTieDistance = kLineTieDistance;

// The distance (window pixels) a triangle's edge may lie from where the reference puts it in a
// rasterizer that snaps vertices to 2^-subpixel_bits pixel: half a step in x and in y moves a vertex,
// and so any point of an edge, by at most half a step times sqrt(2); the GPU's float vertex stage
// adds its kTriangleTieDistance in each axis.
double conformant_edge_latitude(int subpixel_bits);

// Which ties the rasterizer reports, and the conformant level's latitudes: all off by default.
struct TieState {
    // Lines also report their coverage ties (CoverageTie), undrawn ones too: the line is also set up
    // with both ends moved by (±kLineTieDistance, ±kLineTieDistance), and a pixel that one of these
    // placements decides otherwise is a tie, CoverageTie::drawn or, not drawn here, undrawn.
    bool line_ties = false;
    // Triangles too report the samples whose coverage depends on which way a vertex within
    // kTriangleTieDistance of a rounding boundary snaps (multisampled, a sample near the outline).
    bool triangle_ties = false;
    // The conformant level (docs/image-match.md): with edge_latitude > 0, every sample within that
    // distance (window pixels) of a triangle's unsnapped edge is a coverage tie, whatever the sample
    // count: what a rasterizer of coarser subpixel precision, or with another tie rule, may decide
    // otherwise. With line_latitude > 0 a line's ties come from its ends moved by that much instead of
    // kLineTieDistance (one pixel: the latitude GL grants line rasterizers other than the diamond rule).
    double edge_latitude = 0.0;
    double line_latitude = 0.0;
    // Edge i (vertex i to i + 1) of the triangle given is shared with another drawn triangle, so that
    // a sample near it is covered by one of the two in any conformant rasterizer (GL 4.6 §14.6.1:
    // adjacent polygons produce a fragment on their shared edge exactly once). Clipped: none.
    std::array<bool, 3> shared_edges{};
    // The conformant level: with snapped_interpolation_bits > 0 each triangle fragment also carries
    // the depth and varyings interpolated from the vertices rounded to the nearest point of the
    // 2^-snapped_interpolation_bits grid (FragmentTies::snapped_depth, snapped_varyings); coverage is
    // not affected. GL leaves the precision of the attribute setup to the implementation.
    int snapped_interpolation_bits = 0;
    // A test's stand-in for such a GPU: the fragment's own depth and varyings are the snapped ones.
    bool interpolate_snapped = false;
};

// What a fragment (Fragment::ties) reports of the ties its state asked for.
struct FragmentTies {
    // The conformant level: a drawn tie whose samples lie near shared edges only (TieState's
    // shared_edges), where GL lets no sample go uncovered: the neighbour covers it, never nothing.
    bool across_shared_edge = false;
    CoverageTie coverage_tie = CoverageTie::none;  // of every sample in the fragment's coverage
    // With TieState::snapped_interpolation_bits: the depth and varyings at the centre from the
    // triangle's vertices snapped to that grid (the attribute planes of a GPU that sets them up from
    // its snapped window coordinates); otherwise equal to the fragment's depth and varyings.
    double snapped_depth = 0.0;
    Varyings snapped_varyings{};
};

}  // namespace phonglab
