// The GL-rules rasterizer's entry points: a primitive clipped (raster_clip.h), then set up as a
// triangle (setup_triangle.cpp) or a line (setup_line.cpp), each filled by one scan of integer edge
// functions (raster_scan.h); and the sample layouts and per-sample depth that they share.
#include "core/raster/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/raster/raster_clip.h"
#include "core/raster/raster_scan.h"
#include "core/raster/setup_line.h"
#include "core/raster/setup_triangle.h"

namespace phonglab {

using raster::kHalfPixel;
using raster::kSubpixelOne;
using raster::snap;

SampleLayout sample_layout(const std::vector<glm::dvec2>& positions) {
    if (positions.empty() || positions.size() > static_cast<std::size_t>(kMaxSamples))
        throw std::invalid_argument("a sample layout has 1 to " + std::to_string(kMaxSamples) +
                                    " samples, not " + std::to_string(positions.size()));
    SampleLayout layout;
    layout.count = static_cast<int>(positions.size());
    for (std::size_t s = 0; s < positions.size(); ++s) {
        glm::dvec2 p = positions[s];
        if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0))
            throw std::invalid_argument("a sample position must lie in [0, 1)²");
        layout.at[s] = {snap(p.x), snap(p.y)};
    }
    return layout;
}

double Fragment::sample_depth(const SampleLayout& layout, int s) const {
    if (layout.count == 1) return depth;  // the centre's, as it always was
    constexpr double kPerSubpixel = 1.0 / static_cast<double>(kSubpixelOne);
    double at = depth + depth_slope.x * (static_cast<double>(layout.at[s].x - kHalfPixel) * kPerSubpixel) +
                depth_slope.y * (static_cast<double>(layout.at[s].y - kHalfPixel) * kPerSubpixel);
    return std::clamp(at, 0.0, 1.0);  // GL clamps to the depth range
}

void rasterize_triangle(const std::array<RasterVertex, 3>& triangle, const RasterState& state,
                        const FragmentShader& shader) {
    if (state.width <= 0 || state.height <= 0) return;
    raster::ClipPolygon polygon = raster::clip_triangle(triangle, state.varying_count);
    if (polygon.count < 3) return;
    if (polygon.count == 3 && std::all_of(triangle.begin(), triangle.end(), raster::inside_all_planes))
        return raster::fill_polygon(polygon, state, shader);
    RasterState clipped = state;  // new edges, shared with nothing known
    clipped.ties.shared_edges = {};
    raster::fill_polygon(polygon, clipped, shader);
}

void rasterize_line(const std::array<RasterVertex, 2>& line, const RasterState& state,
                    const FragmentShader& shader) {
    if (state.width <= 0 || state.height <= 0) return;
    std::optional<std::array<RasterVertex, 2>> clipped = raster::clip_line(line, state.varying_count);
    if (!clipped) return;
    const auto& [a, b] = *clipped;
    if (!(a.clip.w > 0.0 && b.clip.w > 0.0)) return;
    raster::draw_line(a, b, state, shader);
}

}  // namespace phonglab
