// The egg as an indexed triangle mesh: an (n+1)² grid in (u, v), evaluated once per row and column,
// plus the top pole for odd n (whose grid has no row at u = ½).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/mesh.h"

namespace phonglab {
namespace {

// Everything a grid row needs, in float: position = (f·cos, g, f·sin), normal = (radial·cos, up, radial·sin).
struct RowCoefficients {
    float f;
    float g;
    float radial;
    float up;
};

// Row N − i is row i mirrored (f and g′ are odd about u = ½, f′ and g even); building it that way,
// rather than from the rounded 1 − u, makes the seam X(u, 1) = X(1 − u, 0) hold bit for bit.
EggProfile row_profile(int i, int n) {
    if (2 * i <= n) return egg_profile(static_cast<double>(i) / n);
    EggProfile mirror = egg_profile(static_cast<double>(n - i) / n);
    return {-mirror.f, mirror.df, mirror.g, -mirror.dg};
}

RowCoefficients row_coefficients(const EggProfile& p, NormalMode normals) {
    double inverse_length = 1.0 / std::hypot(p.dg, p.df);  // |(g′cos, −f′, g′sin)| depends on u only
    double radial = -p.dg * inverse_length, up = p.df * inverse_length;  // egg_normal_fixed
    if (normals == NormalMode::raw) {
        // normalize(π·f·(g′cos, −f′, g′sin)) = sign(f)·(g′cos, −f′, g′sin)/length, zero on the poles.
        double sign = p.f > 0.0 ? 1.0 : p.f < 0.0 ? -1.0 : 0.0;
        radial *= -sign;
        up *= -sign;
    }
    return {static_cast<float>(p.f), static_cast<float>(p.g), static_cast<float>(radial),
            static_cast<float>(up)};
}

void write_vertices(int n, NormalMode normals, Vertex* out) {
    std::vector<float> cos_v(n + 1), sin_v(n + 1);
    for (int j = 0; j <= n; ++j) {
        CosSinPi a = cos_sin_pi(static_cast<double>(j) / n);
        cos_v[j] = static_cast<float>(a.cos);
        sin_v[j] = static_cast<float>(a.sin);
    }
    for (int i = 0; i <= n; ++i) {
        RowCoefficients r = row_coefficients(row_profile(i, n), normals);
        for (int j = 0; j <= n; ++j, ++out) {
            float c = cos_v[j], s = sin_v[j];
            *out = {{r.f * c, r.g, r.f * s}, {r.radial * c, r.up, r.radial * s}};
        }
    }
    // Odd n: the grid misses u = ½, so the top pole is a vertex of its own after the grid, with the
    // normal the even grids give it there (vertical for fixed normals, zero for raw ones).
    if (n % 2 != 0) {
        RowCoefficients top = row_coefficients(egg_profile(0.5), normals);
        *out = {{0.0f, top.g, 0.0f}, {0.0f, top.up, 0.0f}};
    }
}

std::size_t vertex_count(int n) {
    std::size_t side = static_cast<std::size_t>(n) + 1;
    return side * side + (n % 2 != 0 ? 1 : 0);
}

// 2n² − 4n for even n: four pole row pairs (u = 0, ½ from both sides, 1) keep one triangle per quad.
// 2n² − 2n for odd n: two pole row pairs, and the bridge row pair is a fan of 2n around the pole.
std::size_t triangle_count(int n) {
    std::size_t nn = static_cast<std::size_t>(n);
    return n % 2 == 0 ? 2 * nn * nn - 4 * nn : 2 * nn * nn - 2 * nn;
}

struct IndexWriter {
    std::uint32_t* out;
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        out[0] = a;
        out[1] = b;
        out[2] = c;
        out += 3;
    }
};

// What sets a row pair's triangles apart: the half it lies in and the pole rows it touches.
struct RowPairKind {
    bool bridge;          // odd n: the pair straddling u = ½, filled by write_bridge
    bool lower;           // below u = ½
    bool starts_on_pole;  // row i is a pole (u = 0, or u = ½ for even n)
    bool ends_on_pole;    // row i + 1 is
    bool operator==(const RowPairKind&) const = default;
};

RowPairKind row_pair_kind(int i, int n) {
    return {2 * i + 1 == n, 2 * (i + 1) <= n, i == 0 || 2 * i == n, i + 1 == n || 2 * (i + 1) == n};
}

// Columns [first, end) of a row pair or of the bridge.
struct Columns {
    std::uint32_t first, end;
};

// Quad a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1). X_u × X_v points outward below u = ½
// and inward above it, so the two halves take opposite vertex orders; a triangle with two vertices
// on a pole row (all one point) is left out.
void write_row_pair(int i, int n, Columns columns, IndexWriter& w) {
    const std::uint32_t row = static_cast<std::uint32_t>(n + 1);
    const RowPairKind kind = row_pair_kind(i, n);
    for (std::uint32_t j = columns.first; j < columns.end; ++j) {
        std::uint32_t a = i * row + j, b = a + row, c = b + 1, d = a + 1;
        if (kind.lower) {
            if (!kind.ends_on_pole) w.triangle(a, b, c);
            if (!kind.starts_on_pole) w.triangle(a, c, d);
        } else {
            if (!kind.ends_on_pole) w.triangle(a, c, b);
            if (!kind.starts_on_pole) w.triangle(a, d, c);
        }
    }
}

// Odd n: rows i and i+1 straddle u = ½ at the same height, on opposite sides of the axis (f has
// opposite signs), so their grid quads would be bowties through the axis. Instead a fan joins the
// 2n-gon around them to the top pole T (the vertex after the grid): P_j = (i, j) and
// Q_j = (i+1, n−j) are mirror images across z = 0, and counter-clockwise seen from above the polygon
// runs Q_0 … Q_n = P_n … P_0 = Q_0, so the triangles are (T, Q_j, Q_{j+1}) and (T, P_{j+1}, P_j).
void write_bridge(int i, int n, Columns columns, IndexWriter& w) {
    const std::uint32_t row = static_cast<std::uint32_t>(n + 1), last = static_cast<std::uint32_t>(n);
    const std::uint32_t top = row * row;
    auto p = [&](std::uint32_t j) { return i * row + j; };
    auto q = [&](std::uint32_t j) { return (i + 1) * row + (last - j); };
    for (std::uint32_t j = columns.first; j < columns.end; ++j) {
        w.triangle(top, q(j), q(j + 1));
        w.triangle(top, p(j + 1), p(j));
    }
}

// Column block by column block (kEggColumnBlocks of them, as wide as n allows), each from the bottom
// pole to the top: so a run of consecutive triangles is a patch of the surface with nearly one
// normal, which triangle_clusters() can skip as a whole when it faces away from the eye.
// Within a block, row pairs of one kind have the same triangles one grid row apart, so each after
// the first is its predecessor plus n + 1: a loop the compiler vectorises, where writing triangle
// by triangle is a scalar store per index. All but at most six of the n row pairs are such copies.
void write_indices(int n, std::uint32_t* out) {
    IndexWriter w{out};
    const std::uint32_t row = static_cast<std::uint32_t>(n + 1), columns = static_cast<std::uint32_t>(n);
    const std::uint32_t width = (columns + kEggColumnBlocks - 1) / kEggColumnBlocks;
    for (std::uint32_t first = 0; first < columns; first += width) {
        const Columns block{first, std::min(first + width, columns)};
        const std::uint32_t* previous = w.out;
        for (int i = 0; i < n; ++i) {
            std::uint32_t* start = w.out;
            if (i > 0 && row_pair_kind(i, n) == row_pair_kind(i - 1, n)) {
                const std::size_t length = static_cast<std::size_t>(start - previous);
                for (std::size_t k = 0; k < length; ++k) start[k] = previous[k] + row;
                w.out += length;
            } else if (row_pair_kind(i, n).bridge) {
                write_bridge(i, n, block, w);
            } else {
                write_row_pair(i, n, block, w);
            }
            previous = start;
        }
    }
    assert(w.out == out + 3 * triangle_count(n));
}

}  // namespace

Mesh build_egg_mesh(int n, NormalMode normals) {
    if (n < kMinTessellation || n > kMaxTessellation)
        throw std::invalid_argument("egg tessellation " + std::to_string(n) + " is outside [" +
                                    std::to_string(kMinTessellation) + ", " +
                                    std::to_string(kMaxTessellation) + "]");
    Mesh mesh;
    mesh.vertices.resize(vertex_count(n));
    mesh.indices.resize(3 * triangle_count(n));
    write_vertices(n, normals, mesh.vertices.data());
    write_indices(n, mesh.indices.data());
    return mesh;
}

}  // namespace phonglab
