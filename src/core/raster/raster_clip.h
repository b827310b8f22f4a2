// Clipping against the whole view volume, |x|, |y|, |z| ≤ w, where llvmpipe's draw module clips:
// triangles by Sutherland–Hodgman into a convex polygon, lines by Liang–Barsky. No guard band
// (docs/image-match.md#the-reference-follows-llvmpipe says what one would change). Private to the
// rasterizer.
#pragma once

#include <array>
#include <optional>

#include <glm/vec4.hpp>

#include "core/raster/rasterizer.h"

namespace phonglab::raster {

inline constexpr int kClipPlaneCount = 6;

// Signed distance to a plane of the view volume, ≥ 0 inside: near, far, right, left, top, bottom.
double plane_distance(int plane, const glm::dvec4& c);

// Clip-space interpolation is exact for attributes that GL interpolates perspective-correctly.
RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, double t, int varying_count);

// A convex polygon during Sutherland–Hodgman clipping: each plane adds at most one vertex.
struct ClipPolygon {
    std::array<RasterVertex, 3 + kClipPlaneCount> vertices;
    int count = 0;
};

bool inside_all_planes(const RasterVertex& v);

// The triangle clipped: itself where all three vertices are inside, else a polygon of up to nine.
ClipPolygon clip_triangle(const std::array<RasterVertex, 3>& triangle, int varying_count);

// The part of the segment inside the view volume, its ends interpolated; none where nothing is left.
std::optional<std::array<RasterVertex, 2>> clip_line(const std::array<RasterVertex, 2>& line, int varying_count);

}  // namespace phonglab::raster
