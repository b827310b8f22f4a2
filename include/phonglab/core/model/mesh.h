// Triangle meshes as the GPU and the CPU reference both consume them: the egg, gluSphere's sphere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace phonglab {

// The vertex layout uploaded to the GPU as it is: position then normal, tightly packed floats.
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 24, "the GPU vertex layout is 6 packed floats");

// std::allocator, except that resize() and MeshBuffer(n) default-initialise: Vertex and uint32_t are
// then left unwritten, so a builder that fills every element writes each byte once, not zero first.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    using value_type = T;
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

// A std::vector (data(), size(), operator[], begin/end, push_back) whose resize(n) leaves new
// elements indeterminate: write them before reading.
template <class T>
using MeshBuffer = std::vector<T, DefaultInitAllocator<T>>;

struct Mesh {
    MeshBuffer<Vertex> vertices;
    MeshBuffer<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside

    std::size_t triangle_count() const { return indices.size() / 3; }
    std::size_t bytes() const {
        return vertices.size() * sizeof(Vertex) + indices.size() * sizeof(std::uint32_t);
    }
};

enum class NormalMode { raw, fixed };

inline constexpr int kMinTessellation = 2;
inline constexpr int kMaxTessellation = 2048;  // (N+1)² vertices: about 200 MB at the cap

inline constexpr std::uint32_t kEggColumnBlocks = 16;  // the index buffer's order: see build_egg_mesh

// The egg as an (n+1)×(n+1) grid, u = i/n (rows), v = j/n (columns), vertex i·(n+1) + j.
// Degenerate triangles at the poles are left out; for odd n, whose grid has no row at u = ½, the top
// pole is one more vertex, (n+1)², and the two rows straddling u = ½ are joined to it by a fan of
// 2n triangles, not by grid quads: every n draws both poles. Throws std::invalid_argument outside
// [kMinTessellation, kMaxTessellation]. The triangles come in kEggColumnBlocks blocks of columns
// (fewer when n is smaller), each block row pair by row pair from u = 0 to u = 1: consecutive
// triangles are neighbours on the surface (see triangle_clusters).
Mesh build_egg_mesh(int n, NormalMode normals);

// gluSphere(radius, slices, stacks) with GLU_SMOOTH normals and GLU_OUTSIDE orientation, as GL
// would assemble its triangle fans and quad strips: axis along z, stacks from +z to −z,
// normal = position / radius. Throws std::invalid_argument for slices < 3, stacks < 2 or radius ≤ 0;
// like GLU, clamps slices and stacks to 239. Fan triangles are (v0, vk, vk+1); quad strip quad k,
// (v2k, v2k+1, v2k+3, v2k+2), is split into (v2k, v2k+1, v2k+3) and (v2k, v2k+3, v2k+2).
Mesh build_sphere_mesh(double radius, int slices, int stacks);

}  // namespace phonglab
