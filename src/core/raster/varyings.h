// The attributes a vertex carries to its fragments: shared by the rasterizer (rasterizer.h) and its
// tie outputs (raster_ties.h).
#pragma once

#include <array>

namespace phonglab {

inline constexpr int kMaxVaryings = 8;
using Varyings = std::array<double, kMaxVaryings>;

}  // namespace phonglab
