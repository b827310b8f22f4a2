// The sphere mesh against the tests' own gluSphere: the same triangles GL would assemble, in order.
#include "catch_compat.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "glu_sphere_reference.h"
#include "phonglab/core/model/mesh.h"

using namespace phonglab;
using glu_reference::DrawStyle;
using glu_reference::ImmediateMode;

namespace {

ImmediateMode glu_fill(double radius, int slices, int stacks) {
    ImmediateMode gl;
    glu_reference::glu_sphere(gl, radius, slices, stacks, DrawStyle::fill);
    return gl;
}

const Vertex& corner(const Mesh& mesh, std::size_t t, int k) {
    return mesh.vertices[mesh.indices[3 * t + k]];
}

}  // namespace

TEST_CASE("build_sphere_mesh gives gluSphere's triangles, positions and normals, in GL's order", "[sphere]") {
    // Both sides do the same GLfloat operations in the same order, so they must agree exactly;
    // any difference is a departure from GLU. (The lab's sample sphere first.) stacks ≤ slices:
    // beyond that GLU's bottom apex normal reads a cache entry it never set.
    struct Case {
        double radius;
        int slices, stacks;
    };
    for (Case c : {Case{3, 10, 10}, Case{1, 3, 2}, Case{0.5, 6, 5}, Case{2.5, 17, 9}, Case{7, 239, 239}}) {
        CAPTURE(c.radius, c.slices, c.stacks);
        Mesh mesh = build_sphere_mesh(c.radius, c.slices, c.stacks);
        ImmediateMode gl = glu_fill(c.radius, c.slices, c.stacks);
        REQUIRE(mesh.triangle_count() == gl.triangles.size());
        CHECK(mesh.triangle_count() == static_cast<std::size_t>(2 * c.slices * (c.stacks - 1)));
        std::size_t mismatches = 0;
        for (std::size_t t = 0; t < gl.triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const Vertex& v = corner(mesh, t, k);
                const auto& expected = gl.triangles[t][k];
                if (v.position != expected.position || v.normal != expected.normal) {
                    if (++mismatches <= 3) {
                        CAPTURE(t, k, v.position, expected.position, v.normal, expected.normal);
                        CHECK(false);
                    }
                }
            }
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("sphere triangles are counter-clockwise seen from outside, normal = position / radius",
          "[sphere]") {
    struct Case {
        double radius;
        int slices, stacks;
    };
    for (Case c : {Case{3, 10, 10}, Case{1, 3, 2}, Case{0.5, 6, 5}, Case{1, 4, 30}, Case{7, 239, 239}}) {
        CAPTURE(c.radius, c.slices, c.stacks);
        Mesh mesh = build_sphere_mesh(c.radius, c.slices, c.stacks);
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            glm::vec3 a = corner(mesh, t, 0).position, b = corner(mesh, t, 1).position,
                      c2 = corner(mesh, t, 2).position;
            CAPTURE(t, a, b, c2);
            CHECK(glm::dot(glm::cross(b - a, c2 - a), a + b + c2) > 0.0f);
        }
        // Float sines and cosines, one or two roundings each: 1e-6. The −z apex normal carries
        // sin(float π) ≈ −8.7e-8 in y, as GLU's does.
        for (const Vertex& v : mesh.vertices) {
            CAPTURE(v.position, v.normal);
            CHECK(glm::length(v.normal - v.position / static_cast<float>(c.radius)) <= 1e-6f);
        }
    }
}

TEST_CASE("build_sphere_mesh rejects what gluSphere cannot draw and clamps like GLU", "[sphere]") {
    CHECK_THROWS_AS(build_sphere_mesh(1, 2, 10), std::invalid_argument);
    CHECK_THROWS_AS(build_sphere_mesh(1, 10, 1), std::invalid_argument);
    CHECK_THROWS_AS(build_sphere_mesh(0, 10, 10), std::invalid_argument);
    CHECK_THROWS_AS(build_sphere_mesh(-1, 10, 10), std::invalid_argument);
    CHECK_THROWS_AS(build_sphere_mesh(std::numeric_limits<double>::quiet_NaN(), 10, 10),
                    std::invalid_argument);
    CHECK_THROWS_AS(build_sphere_mesh(std::numeric_limits<double>::infinity(), 10, 10),
                    std::invalid_argument);
    // GLU caps slices and stacks at CACHE_SIZE − 1 = 239.
    Mesh clamped = build_sphere_mesh(1, 1000, 500), capped = build_sphere_mesh(1, 239, 239);
    REQUIRE(clamped.vertices.size() == capped.vertices.size());
    REQUIRE(clamped.indices == capped.indices);
    for (std::size_t k = 0; k < clamped.vertices.size(); ++k) {
        CAPTURE(k);
        REQUIRE(clamped.vertices[k].position == capped.vertices[k].position);
    }
}
