// How long the egg mesh takes to build, against the floor of writing the same bytes with memset
// (mesh_build_timing.h), for N = 64, 256 and 1024, on fresh pages and on reused memory.
#include <cstdio>
#include <initializer_list>

#include "phonglab/app/cli/bench/mesh_build_timing.h"

namespace {

constexpr int kRuns = 15;

void print_table(const char* title, phonglab::bench::Memory memory) {
    std::printf("\n%s\n", title);
    std::printf("%6s %10s %10s %8s %11s %8s %7s\n", "N", "bytes", "build ms", "faults", "memset ms", "faults",
                "ratio");
    for (int n : {64, 256, 1024}) {
        phonglab::bench::MeshBuildTiming t = phonglab::bench::time_mesh_build(n, memory, kRuns);
        std::printf("%6d %10zu %10.3f %8ld %11.3f %8ld %7.2f\n", n, t.bytes, t.build_ms, t.build_faults,
                    t.memset_ms, t.memset_faults, t.build_ms / t.memset_ms);
    }
}

}  // namespace

int main() {
    std::printf("egg mesh build (NormalMode::fixed) vs memset of the same bytes; median of %d runs,\n",
                kRuns);
    std::printf("faults = minor page faults per run; ratio = build / memset\n");
    print_table("fresh: malloc + write + free per run (blocks >= 128 KiB from mmap)", phonglab::bench::Memory::fresh);
    print_table("warm: reused memory (memset into one live buffer)", phonglab::bench::Memory::reused);
    return 0;
}
