// The conformant level's record of each line the reference draws (line_record.h): its ideal
// fragments, and where it can be told apart from everything else drawn. Private to the reference.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <set>
#include <vector>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/sparse_layer.h"
#include "core/raster/rasterizer.h"

namespace phonglab {

struct IdealFragment {
    int x = 0, y = 0;  // GL window coordinates (y up)
    double depth = 0.0;
};

// Whether a line fragment at (x, y) (GL window coordinates) of this depth is in front of what is
// drawn there for every conformant rasterizer (the conformant level's depth ties taken into account).
using SurelyInFront = std::function<bool(int x, int y, double depth)>;

class LineRecorder {
public:
    LineRecorder(int width, int height);

    // Before a line is drawn: its ends as the GPU is given them (model space, in floats), the fragments
    // the reference gives it (the unmoved placement's), and its colour. A line whose fragments are not
    // one per column or per row in a run (none: clipped away, or shorter than the diamond rule draws)
    // is counted but not recorded, and so is a line given as an earlier one was: GL draws the same
    // fragments for it (its invariance rules), so the earlier record judges both.
    using Ends = std::array<float, 6>;
    // `line` is the segment in clip space, for the diamond-exit rule's ends (LineRecord::slack).
    void add(const Ends& ends, const std::array<RasterVertex, 2>& line, const std::vector<IdealFragment>& fragments,
             const std::array<std::uint8_t, 4>& colour, const SurelyInFront& surely_in_front);

    // After everything is drawn: a position is clear only where no other line reaches and every
    // outcome of its pixels (the image and its alternatives) is the line's colour or far from it.
    std::vector<LineRecord> finish(const Image& image, const std::vector<SparseLayer>& alternatives) &&;

private:
    std::array<int, 2> slack(const LineRecord& line, const std::array<RasterVertex, 2>& clip) const;

    int width_, height_, next_index_ = 0;
    std::vector<LineRecord> lines_;
    std::vector<std::uint8_t> reach_;
    std::set<Ends> seen_;  // per pixel (top row first): how many lines reach it, at most 2
};

}  // namespace phonglab
