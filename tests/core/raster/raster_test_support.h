// What the rasterizer's tests share: vertices placed in window coordinates, a plain state, and the
// pixels a primitive draws (how often each, as a set, in a block).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "catch_compat.h"
#include "core/raster/rasterizer.h"

namespace phonglab::raster_test {

using Pixel = std::pair<int, int>;  // GL window coordinates (x, y), y up

// A clip-space vertex that lands on window position (x, y) of a width×height target.
inline RasterVertex at_window(double x, double y, int width, int height, double z_ndc = 0.0, double w = 1.0) {
    RasterVertex v;
    v.clip = glm::dvec4((2.0 * x / width - 1.0) * w, (2.0 * y / height - 1.0) * w, z_ndc * w, w);
    return v;
}

inline RasterState state_of(int width, int height, CullFace cull = CullFace::back,
                     HorizontalEdgeRule rule = kLlvmpipeHorizontalEdgeRule) {
    return RasterState{width, height, cull, rule, kMaxVaryings};
}

// How often each pixel was drawn.
struct Coverage {
    int width, height;
    std::vector<int> hits;
    Coverage(int w, int h) : width(w), height(h), hits(static_cast<std::size_t>(w) * h, 0) {}

    FragmentShader shader() {
        return [this](const Fragment& f) {
            REQUIRE(f.x >= 0);
            REQUIRE(f.y >= 0);
            REQUIRE(f.x < width);
            REQUIRE(f.y < height);
            ++hits[static_cast<std::size_t>(f.y) * width + f.x];
        };
    }
    int at(int x, int y) const { return hits[static_cast<std::size_t>(y) * width + x]; }
    int most() const { return *std::max_element(hits.begin(), hits.end()); }
    std::set<Pixel> pixels() const {
        std::set<Pixel> out;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                if (at(x, y) > 0) out.insert({x, y});
        return out;
    }
};

inline std::set<Pixel> block(int x0, int x1, int y0, int y1) {  // inclusive bounds
    std::set<Pixel> out;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) out.insert({x, y});
    return out;
}

inline std::vector<Fragment> fragments_of(const std::array<RasterVertex, 3>& triangle, const RasterState& state) {
    std::vector<Fragment> out;
    rasterize_triangle(triangle, state, [&](const Fragment& f) { out.push_back(f); });
    return out;
}

inline std::vector<Pixel> line_pixels(glm::dvec2 a, glm::dvec2 b, int width, int height) {
    std::vector<Pixel> out;
    rasterize_line({at_window(a.x, a.y, width, height), at_window(b.x, b.y, width, height)},
                   state_of(width, height, CullFace::none), [&](const Fragment& f) {
                       out.push_back({f.x, f.y});
                   });
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace phonglab::raster_test
