// Normal lines and the wire marker sphere, against the mesh and the tests' own gluSphere.
#include "catch_compat.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "glu_sphere_reference.h"
#include "phonglab/core/model/lines.h"
#include "phonglab/core/model/mesh.h"

using namespace phonglab;

TEST_CASE("normal_lines: vertex to vertex + length·normal, one pair per vertex, zero normals kept",
          "[lines]") {
    for (NormalMode mode : {NormalMode::raw, NormalMode::fixed}) {
        for (float length : {1.0f, 0.25f}) {
            Mesh mesh = build_egg_mesh(4, mode);  // raw mode has zero normals on the pole rows
            std::vector<glm::vec3> lines = normal_lines(mesh, length);
            REQUIRE(lines.size() == 2 * mesh.vertices.size());
            std::size_t zero_length = 0;
            for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
                const Vertex& v = mesh.vertices[k];
                CAPTURE(k, length, v.position, v.normal);
                CHECK(lines[2 * k] == v.position);
                CHECK(glm::length(lines[2 * k + 1] - (v.position + length * v.normal)) <= 1e-6f);
                zero_length += lines[2 * k] == lines[2 * k + 1];
            }
            // Three pole rows of five vertices each: u = 0, ½, 1.
            CHECK(zero_length == (mode == NormalMode::raw ? 15u : 0u));
        }
    }
    CHECK(normal_lines(Mesh{}, 1.0f).empty());
}

TEST_CASE("wire_sphere_lines is gluSphere's GLU_LINE drawing as GL_LINES pairs", "[lines]") {
    struct Case {
        double radius;
        int slices, stacks;
    };
    for (Case c : {Case{kMarkerRadius, kMarkerSlices, kMarkerStacks}, Case{3, 10, 10}, Case{1, 3, 2},
                   Case{2, 5, 40}}) {
        CAPTURE(c.radius, c.slices, c.stacks);
        std::vector<glm::vec3> lines = wire_sphere_lines(c.radius, c.slices, c.stacks);
        glu_reference::ImmediateMode gl;
        glu_reference::glu_sphere(gl, c.radius, c.slices, c.stacks, glu_reference::DrawStyle::line);
        // (stacks − 1) circles of slices segments, then slices meridians of stacks segments.
        std::size_t segments = c.slices * (c.stacks - 1) + c.slices * c.stacks;
        REQUIRE(gl.segments.size() == segments);
        REQUIRE(lines.size() == 2 * segments);
        for (std::size_t s = 0; s < segments; ++s) {
            CAPTURE(s, lines[2 * s], lines[2 * s + 1], gl.segments[s][0], gl.segments[s][1]);
            CHECK(lines[2 * s] == gl.segments[s][0]);  // the same float products: exact
            CHECK(lines[2 * s + 1] == gl.segments[s][1]);
        }
        for (const glm::vec3& p : lines) {
            CAPTURE(p);
            CHECK(std::abs(glm::length(p) - static_cast<float>(c.radius)) <=
                  1e-6f * static_cast<float>(c.radius));
        }
    }
    CHECK_THROWS_AS(wire_sphere_lines(0.5, 2, 5), std::invalid_argument);
}
