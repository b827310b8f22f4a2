// Which edges of a mesh two front-facing triangles share: where GL lets no sample go uncovered.
#include "core/model/mesh_edges.h"

#include <map>
#include <tuple>
#include <utility>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phonglab {
namespace {

// Whether each triangle is front-facing in window space (counter-clockwise), all its vertices in
// front of the eye.
bool front_facing(const std::array<glm::dvec4, 3>& clip, int width, int height) {
    std::array<glm::dvec2, 3> p;
    for (int k = 0; k < 3; ++k) {
        if (!(clip[k].w > 0.0)) return false;
        p[k] = {clip[k].x / clip[k].w * width, clip[k].y / clip[k].w * height};
    }
    glm::dvec2 a = p[1] - p[0], b = p[2] - p[0];
    return a.x * b.y - a.y * b.x > 0.0;
}

}  // namespace

std::vector<std::array<bool, 3>> shared_edges(const Mesh& mesh, const std::vector<glm::dvec4>& clip, int width,
                                             int height) {
    using Key = std::array<float, 6>;
    auto key = [&](std::uint32_t i, std::uint32_t j) {
        glm::vec3 a = mesh.vertices[i].position, b = mesh.vertices[j].position;
        if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
        return Key{a.x, a.y, a.z, b.x, b.y, b.z};
    };
    const std::size_t triangles = mesh.indices.size() / 3;
    std::vector<bool> front(triangles);
    std::map<Key, int> uses;
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t* v = &mesh.indices[3 * t];
        front[t] = front_facing({clip[v[0]], clip[v[1]], clip[v[2]]}, width, height);
        if (front[t])
            for (int k = 0; k < 3; ++k) ++uses[key(v[k], v[(k + 1) % 3])];
    }
    std::vector<std::array<bool, 3>> shared(triangles, {false, false, false});
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t* v = &mesh.indices[3 * t];
        if (front[t])
            for (int k = 0; k < 3; ++k) shared[t][k] = uses[key(v[k], v[(k + 1) % 3])] >= 2;
    }
    return shared;
}

}  // namespace phonglab
