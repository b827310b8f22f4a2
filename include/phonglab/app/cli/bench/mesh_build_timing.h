// The mesh build against the floor of writing the same bytes with memset, measured in one run: the
// method behind both src/app/cli/bench/mesh_build_bench.cpp (a table over N) and `phonglab bench` (the
// target at N = 1024). glibc only: mallopt says where the blocks come from.
#pragma once

#include <cstddef>

namespace phonglab::bench {

// Keeps the compiler from dropping a store whose result nobody reads (a memset before free).
inline void escape(const void* p) {
    asm volatile("" : : "g"(p) : "memory");
}

enum class Memory {
    fresh,   // every block of 128 KiB or more from mmap and back: each run writes fresh pages, as a
             // program building its mesh once does
    reused,  // blocks kept in the heap: the build's reused, the memset into one live buffer
};

struct MeshBuildTiming {
    std::size_t bytes = 0;  // the mesh's vertices and indices
    double build_ms = 0.0, memset_ms = 0.0;  // medians
    long build_faults = 0, memset_faults = 0;  // minor page faults per run
};

// Sets malloc's thresholds for `memory` (they stay set), then times `runs` builds of the egg at N = n
// (NormalMode::fixed) and `runs` memsets of its bytes. A fresh measurement needs a heap that has not
// grown yet: take it first.
MeshBuildTiming time_mesh_build(int n, Memory memory, int runs);

}  // namespace phonglab::bench
