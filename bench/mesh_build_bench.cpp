// How long the egg mesh takes to build, against the floor of writing the same bytes with memset.
// The target: build at N = 1024 within 2× a memset of the mesh's bytes, measured in the same run.
#include <malloc.h>  // mallopt: glibc, to say where the blocks come from
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "phonglab/core/mesh.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRuns = 15;

// Keeps the compiler from dropping a store whose result nobody reads (memset before free).
void escape(void* p) {
    asm volatile("" : : "g"(p) : "memory");
}

long page_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

struct Timing {
    double median_ms;
    long faults_per_run;
};

template <class F>
Timing measure(F&& run) {
    std::vector<double> ms;
    long faults_before = page_faults();
    for (int k = 0; k < kRuns; ++k) {
        auto start = Clock::now();
        run();
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    long faults = (page_faults() - faults_before) / kRuns;
    std::nth_element(ms.begin(), ms.begin() + kRuns / 2, ms.end());
    return {ms[kRuns / 2], faults};
}

Timing build(int n) {
    return measure([n] {
        phonglab::Mesh mesh = phonglab::build_egg_mesh(n, phonglab::NormalMode::fixed);
        escape(mesh.vertices.data());
        escape(mesh.indices.data());
    });
}

// The mesh's two blocks, malloc'ed, filled and freed each run as the mesh's vectors are. A non-zero
// byte keeps malloc + memset from becoming calloc (which skips the writes on fresh pages).
Timing fresh_memset(std::size_t vertex_bytes, std::size_t index_bytes) {
    return measure([=] {
        for (std::size_t bytes : {vertex_bytes, index_bytes}) {
            void* p = std::malloc(bytes);
            if (!p) std::abort();
            std::memset(p, 0x5a, bytes);
            escape(p);
            std::free(p);
        }
    });
}

Timing warm_memset(std::size_t bytes) {
    std::vector<unsigned char> buffer(bytes, 1);
    return measure([&] {
        std::memset(buffer.data(), 0x5a, bytes);
        escape(buffer.data());
    });
}

struct Row {
    int n;
    std::size_t bytes;
    Timing build, memset;
};

Row run_row(int n, bool warm) {
    phonglab::Mesh mesh = phonglab::build_egg_mesh(n, phonglab::NormalMode::fixed);
    std::size_t vertex_bytes = mesh.vertices.size() * sizeof(phonglab::Vertex);
    std::size_t index_bytes = mesh.indices.size() * sizeof(std::uint32_t);
    mesh = {};
    Timing memset = warm ? warm_memset(vertex_bytes + index_bytes) : fresh_memset(vertex_bytes, index_bytes);
    return {n, vertex_bytes + index_bytes, build(n), memset};
}

void print_table(const char* title, bool warm) {
    std::printf("\n%s\n", title);
    std::printf("%6s %10s %10s %8s %11s %8s %7s\n", "N", "bytes", "build ms", "faults", "memset ms", "faults",
                "ratio");
    for (int n : {64, 256, 1024}) {
        Row r = run_row(n, warm);
        std::printf("%6d %10zu %10.3f %8ld %11.3f %8ld %7.2f\n", r.n, r.bytes, r.build.median_ms,
                    r.build.faults_per_run, r.memset.median_ms, r.memset.faults_per_run,
                    r.build.median_ms / r.memset.median_ms);
    }
}

}  // namespace

int main() {
    std::printf("egg mesh build (NormalMode::fixed) vs memset of the same bytes; median of %d runs,\n",
                kRuns);
    std::printf("faults = minor page faults per run; ratio = build / memset\n");

    // Every block of 128 KiB or more straight from mmap and back: each run writes fresh pages, as
    // a program building its mesh once does. (A fixed threshold also stops glibc from moving it.)
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    print_table("fresh: malloc + write + free per run (blocks >= 128 KiB from mmap)", false);

    // Blocks kept in the heap and reused: the build against a memset into a buffer already mapped.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    print_table("warm: reused memory (memset into one live buffer)", true);
    return 0;
}
