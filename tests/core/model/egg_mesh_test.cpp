// The egg mesh: layout, vertices on the surface, float normals against double, winding, closure.
#include "catch_compat.h"

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/lines.h"
#include "phonglab/core/model/mesh.h"

using namespace phonglab;

namespace {

// By hand: N² grid quads make 2N² triangles. Even N has four pole row pairs (u = 0, both sides of
// u = ½, u = 1), each keeping one triangle of each of its N quads: 2N² − 4N. Odd N has two, and its
// bridge row pair becomes a fan of 2N triangles around the added top pole: 2N² − 2N.
std::size_t expected_triangles(int n) {
    std::size_t nn = static_cast<std::size_t>(n);
    return n % 2 == 0 ? 2 * nn * nn - 4 * nn : 2 * nn * nn - 2 * nn;
}

// The (N+1)² grid, and for odd N the top pole after it.
std::size_t expected_vertices(int n) {
    return static_cast<std::size_t>((n + 1) * (n + 1) + n % 2);
}

const Vertex& grid_vertex(const Mesh& mesh, int n, int i, int j) {
    return mesh.vertices[i * (n + 1) + j];
}

struct Triangle {
    glm::vec3 a, b, c;
    glm::vec3 cross() const { return glm::cross(b - a, c - a); }
    glm::vec3 centroid() const { return (a + b + c) / 3.0f; }
};

Triangle triangle(const Mesh& mesh, std::size_t t) {
    return {mesh.vertices[mesh.indices[3 * t]].position, mesh.vertices[mesh.indices[3 * t + 1]].position,
            mesh.vertices[mesh.indices[3 * t + 2]].position};
}

double distance(glm::dvec3 a, glm::dvec3 b) {
    return glm::length(a - b);
}

}  // namespace

TEST_CASE("build_egg_mesh rejects N outside [2, 2048] and names it", "[mesh]") {
    using Catch::Matchers::ContainsSubstring;
    for (int n : {-3, 0, 1, kMaxTessellation + 1}) {
        CAPTURE(n);
        CHECK_THROWS_AS(build_egg_mesh(n, NormalMode::fixed), std::invalid_argument);
        CHECK_THROWS_WITH(build_egg_mesh(n, NormalMode::raw),
                          ContainsSubstring(std::to_string(n)) && ContainsSubstring("[2, 2048]"));
    }
    CHECK_NOTHROW(build_egg_mesh(kMinTessellation, NormalMode::fixed));
}

TEST_CASE("egg mesh layout: (N+1)² vertices and the pole for odd N, the triangle counts, the bytes",
          "[mesh]") {
    for (int n : {2, 3, 4, 5, 7, 8, 64, 65}) {
        CAPTURE(n);
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        CHECK(mesh.vertices.size() == expected_vertices(n));
        CHECK(mesh.indices.size() == 3 * expected_triangles(n));
        for (std::uint32_t index : mesh.indices) REQUIRE(index < mesh.vertices.size());
    }
    // N = 2 samples only the poles u = 0, ½, 1: every triangle is degenerate, so the mesh is empty.
    CHECK(build_egg_mesh(2, NormalMode::fixed).triangle_count() == 0);

    const std::size_t n = 1024;
    Mesh mesh = build_egg_mesh(static_cast<int>(n), NormalMode::fixed);
    std::size_t vertices = (n + 1) * (n + 1), triangles = 2 * n * n - 4 * n;  // 1 050 625 and 2 093 056
    CHECK(mesh.triangle_count() == triangles);
    CHECK(mesh.bytes() == vertices * 24 + triangles * 3 * 4);  // 50 331 672 bytes
}

TEST_CASE("every egg mesh vertex lies on the surface, its normals equal the double ones", "[mesh]") {
    // Positions ≤ 5 and normal components ≤ 1 each pass through about two float roundings
    // (≤ 2.4e-7·|value| each): 1e-6 bounds both.
    for (int n : {3, 4, 7, 64}) {
        Mesh fixed = build_egg_mesh(n, NormalMode::fixed), raw = build_egg_mesh(n, NormalMode::raw);
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; j <= n; ++j) {
                double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
                CAPTURE(n, i, j, u, v);
                const Vertex &f = grid_vertex(fixed, n, i, j), &r = grid_vertex(raw, n, i, j);
                CHECK(distance(f.position, egg_point(u, v)) <= 1e-6);
                CHECK(r.position == f.position);
                CHECK(distance(f.normal, egg_normal_fixed(u, v)) <= 1e-6);
                // The mesh's separable sign(f)·(g′c, −f′, g′s)/length is the literal normalised cross
                // product.
                CHECK(distance(r.normal, egg_normal_raw(u, v)) <= 1e-6);
                if (egg_profile(u).f == 0.0) CHECK(r.normal == glm::vec3(0.0f));
                if (i != 0 && i != n && 2 * i != n) {
                    // Raw normals point outward below u = ½, inward above; fixed ones outward everywhere.
                    float side = glm::dot(r.normal, r.position);
                    CHECK((2 * i < n ? side > 0.0f : side < 0.0f));
                }
                CHECK(glm::dot(f.normal, f.position) > 0.0f);
            }
        }
    }
}

TEST_CASE("egg mesh seam and poles: repeated points are bit-for-bit the same", "[mesh]") {
    for (int n : {3, 4, 7, 64, 65}) {
        Mesh fixed = build_egg_mesh(n, NormalMode::fixed), raw = build_egg_mesh(n, NormalMode::raw);
        for (int i = 0; i <= n; ++i) {
            CAPTURE(n, i);
            // X(u, 1) = X(1 − u, 0): column N of row i is column 0 of row N − i.
            CHECK(grid_vertex(fixed, n, i, n).position == grid_vertex(fixed, n, n - i, 0).position);
            CHECK(grid_vertex(fixed, n, i, n).normal == grid_vertex(fixed, n, n - i, 0).normal);
            CHECK(grid_vertex(raw, n, i, n).normal == -grid_vertex(raw, n, n - i, 0).normal);
        }
        for (int i : {0, n / 2, n}) {
            if (i == n / 2 && n % 2 != 0) continue;
            glm::vec3 pole(0.0f, i == n / 2 ? 5.0f : -5.0f, 0.0f);
            for (int j = 0; j <= n; ++j) {
                CAPTURE(n, i, j);
                CHECK(grid_vertex(fixed, n, i, j).position == pole);
                CHECK(grid_vertex(fixed, n, i, j).normal == pole / 5.0f);
            }
        }
    }
}

TEST_CASE("every egg mesh triangle is counter-clockwise seen from outside, none degenerate", "[mesh]") {
    // Outside is where dot(·, X) > 0: the egg is star-shaped about the origin (egg_test), so the
    // geometric normal (b − a) × (c − a) must have a positive dot with the centroid, and agree with
    // the fixed vertex normals too.
    for (int n : {2, 3, 4, 7, 64, 1024}) {
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        REQUIRE(mesh.triangle_count() == expected_triangles(n));
        std::size_t wrong = 0, degenerate = 0, first_bad = mesh.triangle_count();
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            Triangle tri = triangle(mesh, t);
            glm::vec3 normals = mesh.vertices[mesh.indices[3 * t]].normal +
                                mesh.vertices[mesh.indices[3 * t + 1]].normal +
                                mesh.vertices[mesh.indices[3 * t + 2]].normal;
            bool is_degenerate = tri.a == tri.b || tri.b == tri.c || tri.c == tri.a;
            bool is_wrong =
                !(glm::dot(tri.cross(), tri.centroid()) > 0.0f) || !(glm::dot(tri.cross(), normals) > 0.0f);
            degenerate += is_degenerate;
            wrong += is_wrong;
            if ((is_degenerate || is_wrong) && first_bad == mesh.triangle_count()) first_bad = t;
        }
        CAPTURE(n, first_bad);
        CHECK(degenerate == 0);
        CHECK(wrong == 0);
    }
}

TEST_CASE("both poles at every N: vertices at (0, ±5, 0) with vertical normals and normal lines",
          "[mesh]") {
    // Lab task 5.0 checks the top pole vertex and its vertical normal line: odd N (13 is 52 halved
    // twice) has no grid row at u = ½, so the pole is a vertex of its own there.
    for (int n : {3, 4, 7, 13, 26, 65}) {
        CAPTURE(n);
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        for (float y : {5.0f, -5.0f}) {
            std::size_t poles = 0;
            for (const Vertex& v : mesh.vertices)
                poles += v.position == glm::vec3(0.0f, y, 0.0f) && v.normal == glm::vec3(0.0f, y / 5.0f, 0.0f);
            CHECK(poles > 0);
        }
        std::vector<glm::vec3> lines = normal_lines(mesh, 1.0f);
        bool vertical = false;
        for (std::size_t k = 0; k + 1 < lines.size(); k += 2)
            vertical = vertical || (lines[k] == glm::vec3(0.0f, 5.0f, 0.0f) &&
                                    lines[k + 1] == glm::vec3(0.0f, 6.0f, 0.0f));
        CHECK(vertical);
    }
}

TEST_CASE("odd N: the fan across the top covers the cap once and is used by every triangle there",
          "[mesh]") {
    for (int n : {3, 7, 65}) {
        CAPTURE(n);
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        const std::uint32_t top = static_cast<std::uint32_t>((n + 1) * (n + 1));
        REQUIRE(mesh.vertices.size() == top + 1);
        std::size_t count = 0;
        double area = 0.0;  // projected onto the plane y = 0
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            if (mesh.indices[3 * t] != top && mesh.indices[3 * t + 1] != top && mesh.indices[3 * t + 2] != top)
                continue;
            ++count;
            glm::vec3 cross = triangle(mesh, t).cross();
            CHECK(cross.y > 0.0f);  // facing up, out of the egg
            area += 0.5 * cross.y;
        }
        CHECK(count == static_cast<std::size_t>(2 * n));
        // Covered once, no overlaps: the area of the regular 2N-gon of circumradius |f(u_i)|.
        const int i = (n - 1) / 2;  // rows i and i+1 straddle u = ½ at the same height
        double r = std::abs(egg_profile(static_cast<double>(i) / n).f);
        CHECK(area == Approx(n * r * r * std::sin(std::numbers::pi / n)).epsilon(1e-5));
    }
}

TEST_CASE("the egg mesh is closed and consistently oriented, a topological sphere", "[mesh]") {
    // Weld vertices with equal positions (poles, seam); then every directed edge must appear exactly
    // once and its reverse exactly once, and V − E + F = 2.
    for (int n : {3, 4, 5, 7, 8, 64, 65}) {
        CAPTURE(n);
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        std::map<std::array<float, 3>, std::uint32_t> welded;
        std::vector<std::uint32_t> id;
        for (const Vertex& v : mesh.vertices)
            id.push_back(welded.emplace(std::array{v.position.x, v.position.y, v.position.z}, welded.size())
                             .first->second);
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
            for (int k = 0; k < 3; ++k)
                ++edges[{id[mesh.indices[3 * t + k]], id[mesh.indices[3 * t + (k + 1) % 3]]}];
        std::size_t unmatched = 0;
        for (auto [edge, count] : edges) {
            auto reverse = edges.find({edge.second, edge.first});
            if (count != 1 || reverse == edges.end() || reverse->second != 1) ++unmatched;
        }
        CHECK(unmatched == 0);
        long euler = static_cast<long>(welded.size()) - static_cast<long>(edges.size() / 2) +
                     static_cast<long>(mesh.triangle_count());
        CHECK(euler == 2);
    }
}
