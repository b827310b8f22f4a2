#include "core/raster/raster_clip.h"

#include <algorithm>

namespace phonglab::raster {

double plane_distance(int plane, const glm::dvec4& c) {
    switch (plane) {
        case 0:
            return c.w + c.z;
        case 1:
            return c.w - c.z;
        case 2:
            return c.w - c.x;
        case 3:
            return c.w + c.x;
        case 4:
            return c.w - c.y;
        default:
            return c.w + c.y;
    }
}

RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, double t, int varying_count) {
    RasterVertex v;
    v.clip = a.clip + t * (b.clip - a.clip);
    for (int k = 0; k < varying_count; ++k)
        v.varyings[k] = a.varyings[k] + t * (b.varyings[k] - a.varyings[k]);
    return v;
}

bool inside_all_planes(const RasterVertex& v) {
    for (int plane = 0; plane < kClipPlaneCount; ++plane)
        if (plane_distance(plane, v.clip) < 0.0) return false;
    return true;
}

namespace {

ClipPolygon clip_against_plane(const ClipPolygon& in, int plane, int varying_count) {
    ClipPolygon out;
    for (int i = 0; i < in.count; ++i) {
        const RasterVertex& a = in.vertices[i];
        const RasterVertex& b = in.vertices[(i + 1) % in.count];
        double da = plane_distance(plane, a.clip), db = plane_distance(plane, b.clip);
        if (da >= 0.0) out.vertices[out.count++] = a;
        if ((da >= 0.0) != (db >= 0.0)) out.vertices[out.count++] = lerp(a, b, da / (da - db), varying_count);
    }
    return out;
}

}  // namespace

ClipPolygon clip_triangle(const std::array<RasterVertex, 3>& triangle, int varying_count) {
    ClipPolygon polygon;
    for (const RasterVertex& v : triangle) polygon.vertices[polygon.count++] = v;
    if (!std::all_of(triangle.begin(), triangle.end(), inside_all_planes))
        for (int plane = 0; plane < kClipPlaneCount && polygon.count >= 3; ++plane)
            polygon = clip_against_plane(polygon, plane, varying_count);
    return polygon;
}

std::optional<std::array<RasterVertex, 2>> clip_line(const std::array<RasterVertex, 2>& line, int varying_count) {
    double t0 = 0.0, t1 = 1.0;
    for (int plane = 0; plane < kClipPlaneCount; ++plane) {
        double d0 = plane_distance(plane, line[0].clip), d1 = plane_distance(plane, line[1].clip);
        if (d0 < 0.0 && d1 < 0.0) return std::nullopt;
        if (d0 < 0.0) t0 = std::max(t0, d0 / (d0 - d1));
        if (d1 < 0.0) t1 = std::min(t1, d0 / (d0 - d1));
    }
    if (t0 >= t1) return std::nullopt;
    return std::array{t0 > 0.0 ? lerp(line[0], line[1], t0, varying_count) : line[0],
                      t1 < 1.0 ? lerp(line[0], line[1], t1, varying_count) : line[1]};
}

}  // namespace phonglab::raster
