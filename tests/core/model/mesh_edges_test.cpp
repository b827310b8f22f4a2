// Which edges of a mesh two front-facing triangles share: a square of two triangles laid out by
// hand, the seam's duplicated vertices matched by position, and the triangles that share nothing
// (back-facing, or with a vertex behind the eye).
#include "catch_compat.h"

#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/model/mesh_edges.h"

using namespace phonglab;

namespace {

using Shared = std::array<bool, 3>;

// A mesh of the given positions (z = 0, normals unused) and indices, and their clip positions
// (x, y, 0, w): counter-clockwise in x, y is front-facing.
struct TestMesh {
    Mesh mesh;
    std::vector<glm::dvec4> clip;
};

TestMesh test_mesh(std::initializer_list<glm::vec3> positions, std::initializer_list<std::uint32_t> indices) {
    TestMesh m;
    for (glm::vec3 p : positions) {
        m.mesh.vertices.push_back({p, glm::vec3(0.0f, 0.0f, 1.0f)});
        m.clip.push_back({p.x, p.y, 0.0, 1.0});
    }
    for (std::uint32_t i : indices) m.mesh.indices.push_back(i);
    return m;
}

}  // namespace

TEST_CASE("shared_edges: the diagonal of a square of two triangles is shared and its sides are not",
          "[mesh_edges]") {
    // Corners 0 (0, 0), 1 (1, 0), 2 (1, 1), 3 (0, 1), both triangles counter-clockwise. Triangle 0's
    // edges are 0→1, 1→2 and 2→0: only the last is the diagonal. Triangle 1's are 0→2 (the diagonal,
    // the other way round), 2→3 and 3→0.
    TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 3});
    std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 48);
    REQUIRE(shared.size() == 2);
    CHECK(shared[0] == Shared{false, false, true});
    CHECK(shared[1] == Shared{true, false, false});
}

TEST_CASE("shared_edges: a seam's duplicated vertices share the edge by position", "[mesh_edges]") {
    // Triangle 1 uses vertices 4 and 5, copies of 0 and 2 (the seam's duplicates, as a normal of
    // their own would make them): indices differ, positions match, so the diagonal is still shared.
    TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {1, 1, 0}}, {0, 1, 2, 4, 5, 3});
    std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 64);
    CHECK(shared[0] == Shared{false, false, true});
    CHECK(shared[1] == Shared{true, false, false});
    // Moved off by a float's step, the copy is another point: the diagonal is no longer shared.
    m.mesh.vertices[5].position.x = 1.0000001f;
    shared = shared_edges(m.mesh, m.clip, 64, 64);
    CHECK(shared[0] == Shared{false, false, false});
    CHECK(shared[1] == Shared{false, false, false});
}

TEST_CASE("shared_edges: back-facing triangles and triangles behind the eye share no edge", "[mesh_edges]") {
    SECTION("the second triangle clockwise: seen from behind, it neither shares nor lets share") {
        TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 3, 2});
        std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 64);
        CHECK(shared[0] == Shared{false, false, false});
        CHECK(shared[1] == Shared{false, false, false});
    }
    SECTION("a vertex with w ≤ 0 makes its triangle share nothing") {
        TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 3});
        m.clip[3].w = 0.0;  // vertex 3, used by triangle 1 only
        std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 64);
        CHECK(shared[0] == Shared{false, false, false});
        CHECK(shared[1] == Shared{false, false, false});
    }
    SECTION("a degenerate triangle of zero area is not front-facing") {
        TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 2, 0}}, {0, 1, 2, 0, 2, 3});
        std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 64);
        CHECK(shared[0] == Shared{false, false, false});
        CHECK(shared[1] == Shared{false, false, false});
    }
}

TEST_CASE("shared_edges: three front-facing triangles in a fan share each inner edge", "[mesh_edges]") {
    // A fan around vertex 0 over 1, 2, 3, 4: the edges 0–2 and 0–3 are inner, each shared by two.
    TestMesh m = test_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}}, {0, 1, 2, 0, 2, 3, 0, 3, 4});
    std::vector<Shared> shared = shared_edges(m.mesh, m.clip, 64, 64);
    REQUIRE(shared.size() == 3);
    CHECK(shared[0] == Shared{false, false, true});  // 2→0
    CHECK(shared[1] == Shared{true, false, true});   // 0→2 and 3→0
    CHECK(shared[2] == Shared{true, false, false});  // 0→3
    CHECK(shared_edges(Mesh{}, {}, 64, 64).empty());
}
