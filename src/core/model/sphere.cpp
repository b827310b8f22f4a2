// gluSphere's filled sphere as a mesh: the triangles GL assembles from its two fans and quad strips.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "glu_sphere_tables.h"
#include "phonglab/core/model/mesh.h"

namespace phonglab {

namespace {

// GLU keeps each angle in a GLfloat, then takes C's double sin and cos of it; std::sin of a float
// would be sinf, so the rounded angle is handed back as a double.
double glfloat_angle(double angle) {
    return static_cast<float>(angle);
}

}  // namespace

GluSphereTables glu_sphere_tables(double radius, int slices, int stacks) {
    if (slices < 3 || stacks < 2 || !(radius > 0.0) || !std::isfinite(radius))
        throw std::invalid_argument("sphere needs slices >= 3, stacks >= 2 and radius > 0; got slices " +
                                    std::to_string(slices) + ", stacks " + std::to_string(stacks) +
                                    ", radius " + std::to_string(radius));
    GluSphereTables t;
    t.slices = std::min(slices, kGluCacheSize - 1);
    t.stacks = std::min(stacks, kGluCacheSize - 1);
    constexpr double pi = std::numbers::pi;  // GLU's PI, a double

    int around = std::max(t.slices, t.stacks);
    for (int i = 0; i <= around; ++i) {
        double angle = glfloat_angle(2 * pi * i / t.slices);
        t.sin_slice.push_back(static_cast<float>(std::sin(angle)));
        t.cos_slice.push_back(static_cast<float>(std::cos(angle)));
    }
    t.sin_slice[t.slices] = t.sin_slice[0];
    t.cos_slice[t.slices] = t.cos_slice[0];

    for (int j = 0; j <= t.stacks; ++j) {
        double angle = glfloat_angle(pi * j / t.stacks);
        t.sin_stack.push_back(static_cast<float>(std::sin(angle)));
        t.cos_stack.push_back(static_cast<float>(std::cos(angle)));
        t.ring_radius.push_back(static_cast<float>(radius * std::sin(angle)));
        t.ring_z.push_back(static_cast<float>(radius * std::cos(angle)));
    }
    t.ring_radius[0] = 0.0f;  // GLU: "make sure it comes to a point"
    t.ring_radius[t.stacks] = 0.0f;
    return t;
}

namespace {

// The vertex GLU emits on ring j (j = 0 at +z) and slice i, with its GLU_SMOOTH normal.
Vertex ring_vertex(const GluSphereTables& t, int j, int i) {
    float r = t.ring_radius[j];
    return {{r * t.sin_slice[i], r * t.cos_slice[i], t.ring_z[j]},
            {t.sin_slice[i] * t.sin_stack[j], t.cos_slice[i] * t.sin_stack[j], t.cos_stack[j]}};
}

// The apex normals are GLU's glNormal3f before each fan. At the bottom GLU indexes its slice table
// with stacks (its quirk, kept); sin_stack[stacks] = sin(float π) ≈ −8.7e-8 makes that term tiny.
Vertex top_apex(const GluSphereTables& t, float radius) {
    return {{0.0f, 0.0f, radius},
            {t.sin_slice[0] * t.sin_stack[0], t.cos_slice[0] * t.sin_stack[0], t.cos_stack[0]}};
}

Vertex bottom_apex(const GluSphereTables& t, float radius) {
    int k = t.stacks;
    return {{0.0f, 0.0f, -radius},
            {t.sin_slice[k] * t.sin_stack[k], t.cos_slice[k] * t.sin_stack[k], t.cos_stack[k]}};
}

// GL_TRIANGLE_FAN v0 v1 … vn: triangle k is (v0, vk, vk+1).
void add_fan_triangles(Mesh& mesh, std::uint32_t first, std::uint32_t count) {
    for (std::uint32_t k = 1; k + 1 < count; ++k)
        mesh.indices.insert(mesh.indices.end(), {first, first + k, first + k + 1});
}

// GL_QUAD_STRIP v0 v1 … : quad k is (v2k, v2k+1, v2k+3, v2k+2); we split it along v2k–v2k+3 into
// (v2k, v2k+1, v2k+3) and (v2k, v2k+3, v2k+2), both keeping the quad's winding.
void add_quad_strip_triangles(Mesh& mesh, std::uint32_t first, std::uint32_t count) {
    for (std::uint32_t k = 0; 2 * k + 3 < count; ++k) {
        std::uint32_t v = first + 2 * k;
        mesh.indices.insert(mesh.indices.end(), {v, v + 1, v + 3, v, v + 3, v + 2});
    }
}

std::uint32_t vertex_count(const Mesh& mesh) {
    return static_cast<std::uint32_t>(mesh.vertices.size());
}

}  // namespace

Mesh build_sphere_mesh(double radius, int slices, int stacks) {
    const GluSphereTables t = glu_sphere_tables(radius, slices, stacks);
    const float r = static_cast<float>(radius);
    Mesh mesh;
    const std::size_t slices_n = t.slices, stacks_n = t.stacks;
    mesh.vertices.reserve(2 * (slices_n + 2) + 2 * (slices_n + 1) * (stacks_n - 2));
    mesh.indices.reserve(6 * slices_n * (stacks_n - 1));  // 2·slices·(stacks − 1) triangles

    // GLU_FILL without texture: the top fan (rim walked i = slices … 0 for GLU_OUTSIDE), the bottom
    // fan (i = 0 … slices), then one quad strip per inner band, each strip pairing ring j+1 with ring j.
    std::uint32_t first = vertex_count(mesh);
    mesh.vertices.push_back(top_apex(t, r));
    for (int i = t.slices; i >= 0; --i) mesh.vertices.push_back(ring_vertex(t, 1, i));
    add_fan_triangles(mesh, first, vertex_count(mesh) - first);

    first = vertex_count(mesh);
    mesh.vertices.push_back(bottom_apex(t, r));
    for (int i = 0; i <= t.slices; ++i) mesh.vertices.push_back(ring_vertex(t, t.stacks - 1, i));
    add_fan_triangles(mesh, first, vertex_count(mesh) - first);

    for (int j = 1; j + 1 < t.stacks; ++j) {
        first = vertex_count(mesh);
        for (int i = 0; i <= t.slices; ++i) {
            mesh.vertices.push_back(ring_vertex(t, j + 1, i));
            mesh.vertices.push_back(ring_vertex(t, j, i));
        }
        add_quad_strip_triangles(mesh, first, vertex_count(mesh) - first);
    }
    return mesh;
}

}  // namespace phonglab
