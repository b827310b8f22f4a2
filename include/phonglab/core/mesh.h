// Triangle meshes as the GPU and the CPU reference both consume them: the egg, gluSphere's sphere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace phonglab {

// The vertex layout uploaded to the GPU as it is: position then normal, tightly packed floats.
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 24, "the GPU vertex layout is 6 packed floats");

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside

    std::size_t triangle_count() const { return indices.size() / 3; }
    std::size_t bytes() const { return vertices.size() * sizeof(Vertex) + indices.size() * sizeof(std::uint32_t); }
};

enum class NormalMode { raw, fixed };

inline constexpr int kMinTessellation = 2;
inline constexpr int kMaxTessellation = 2048;  // (N+1)² vertices: about 200 MB at the cap

// The egg as an (n+1)×(n+1) grid, u = i/n (rows), v = j/n (columns), vertex i·(n+1) + j.
// Degenerate triangles at the poles are left out. Throws std::invalid_argument outside
// [kMinTessellation, kMaxTessellation].
Mesh build_egg_mesh(int n, NormalMode normals);

// gluSphere(radius, slices, stacks) with GLU_SMOOTH normals and GLU_OUTSIDE orientation, as GL
// would assemble its triangle fans and quad strips: axis along z, stacks from +z to −z,
// normal = position / radius. Throws std::invalid_argument for slices < 3, stacks < 2 or radius ≤ 0.
Mesh build_sphere_mesh(double radius, int slices, int stacks);

}  // namespace phonglab
