#include "phonglab/app/cli/bench/mesh_build_timing.h"

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "phonglab/core/model/mesh.h"
#include "phonglab/app/cli/bench/timing.h"

namespace phonglab::bench {
namespace {

long page_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

struct Median {
    double ms;
    long faults_per_run;
};

template <class Run>
Median measure(int runs, Run&& run) {
    std::vector<double> ms;
    long faults_before = page_faults();
    for (int k = 0; k < runs; ++k) ms.push_back(bench::time_ms(run));
    long faults = (page_faults() - faults_before) / runs;
    return {bench::median(std::move(ms)), faults};
}

}  // namespace

MeshBuildTiming time_mesh_build(int n, Memory memory, int runs) {
    runs = std::max(runs, 1);
    Mesh probe = build_egg_mesh(n, NormalMode::fixed);
    const std::size_t vertex_bytes = probe.vertices.size() * sizeof(Vertex);
    const std::size_t index_bytes = probe.indices.size() * sizeof(std::uint32_t);
    probe = {};
    auto build = [n] {
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        escape(mesh.vertices.data());
        escape(mesh.indices.data());
    };
    Median built, filled;
    if (memory == Memory::fresh) {
        mallopt(M_MMAP_THRESHOLD, 128 * 1024);  // a fixed threshold also stops glibc from moving it
        built = measure(runs, build);
        // The mesh's two blocks, malloc'ed, filled and freed each run as its vectors are. A non-zero
        // byte keeps malloc + memset from becoming calloc (which skips the writes on fresh pages).
        filled = measure(runs, [&] {
            for (std::size_t bytes : {vertex_bytes, index_bytes}) {
                void* p = std::malloc(bytes);
                if (!p) std::abort();
                std::memset(p, 0x5a, bytes);
                escape(p);
                std::free(p);
            }
        });
    } else {
        mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
        build();  // the blocks into the heap
        built = measure(runs, build);
        std::vector<unsigned char> buffer(vertex_bytes + index_bytes, 1);
        filled = measure(runs, [&] {
            std::memset(buffer.data(), 0x5a, buffer.size());
            escape(buffer.data());
        });
    }
    return {vertex_bytes + index_bytes, built.ms, filled.ms, built.faults_per_run, filled.faults_per_run};
}

}  // namespace phonglab::bench
