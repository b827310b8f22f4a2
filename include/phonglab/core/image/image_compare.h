// Whether two renders of one scene match: the checks of docs/image-match.md (coverage, interior, edge band),
// their figures, and a heat map of the differences.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "phonglab/core/image/image.h"

namespace phonglab {

struct CompareTolerances {
    int interior_max = 2;  // per channel, in 1/255 units, where all 8 neighbours are covered in both
    int edge_max = 5;      // per channel (alpha too), in 1/255 units, after a shift of at most one pixel
    double edge_fraction = 0.999;  // share of edge-band pixels that must be within edge_max
};

struct Comparison {
    // 0. something drawn: two images with no covered pixel prove nothing, and do not match
    std::size_t covered_a = 0, covered_b = 0;
    // 1. coverage (alpha > 0): pixels covered in one image only, allowed up to the shorter of the two
    //    silhouettes (a with b and b with a agree, and a wrong image cannot widen its own allowance)
    std::size_t coverage_mismatch = 0;
    std::size_t silhouette_pixels = 0;
    // 2. interior: all 8 neighbours covered in both images
    std::size_t interior_pixels = 0;
    int interior_max_diff = 0;
    double interior_mean_diff = 0.0;
    int worst_x = -1, worst_y = -1;  // the interior pixel with the largest difference (y from the top row)
    // 3. edge band: covered in either image and not interior
    std::size_t edge_pixels = 0;
    std::size_t edge_within = 0;  // both ways: a's pixel found in b's 3×3 around it, and b's in a's
    // background: covered in neither, must be identical
    std::size_t background_mismatch = 0;

    // 5. lines (the conformant level, where the reference records its lines: line_record.h): each
    //    line's fragments held to GL's rules for lines; none judged elsewhere
    std::size_t lines_judged = 0, lines_failed = 0;
    std::vector<std::string> line_failures;  // the first few

    bool coverage_ok = false, interior_ok = false, edge_ok = false, background_ok = false, lines_ok = true;
    bool both_empty() const { return covered_a == 0 && covered_b == 0; }
    bool matches() const {
        return !both_empty() && coverage_ok && interior_ok && edge_ok && background_ok && lines_ok;
    }
};

// The reference as the GPU decided its ties: at each pixel where `alternative` differs from
// `reference` (a marked tie), whichever of the two is closer to `gpu`; every other pixel is the
// reference's. A tie is a depth test between depths closer than float arithmetic can order (a
// normal line's first fragment on the surface it leaves), or a line pixel that the line's ends,
// moved by float rounding, would decide otherwise (rasterizer.h's CoverageTie): GL allows either
// outcome, so the match accepts either. Throws std::invalid_argument when the sizes differ.
struct TieResolution {
    Image image;
    std::size_t marked = 0;  // pixels where an alternative differs from the reference
    std::size_t used = 0;    // of those, where an alternative was taken
};
TieResolution resolve_ties(const Image& gpu, const Image& reference, const Image& alternative);
// The same with any number of alternatives (ReferenceRender::alternatives; the conformant level's
// third outcomes and snapped colours): at each pixel whichever outcome is nearest the GPU's, the
// reference's where two are as near.
TieResolution resolve_ties(const Image& gpu, const Image& reference, const std::vector<Image>& alternatives);

// Throws std::invalid_argument when the sizes differ.
Comparison compare_images(const Image& a, const Image& b, const CompareTolerances& tolerances = {});

// The figures, one check a line, as `phonglab compare` prints them.
std::string describe(const Comparison& comparison, const CompareTolerances& tolerances = {});

// Per pixel the largest RGB difference, black (equal) through red to yellow (≥ 16/255); pixels
// covered in one image only are blue; alpha 255 everywhere. Throws std::invalid_argument when the
// sizes differ.
Image difference_heatmap(const Image& a, const Image& b);

}  // namespace phonglab
