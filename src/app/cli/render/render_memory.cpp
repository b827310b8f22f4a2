// The memory model of docs/memory.md: bytes per pixel by backend and sample count, above what the
// process holds at any size (the program, Mesa's libraries, the scene's mesh).
#include "app/cli/render/render_memory.h"

#include <cstdio>

namespace phonglab::cli {
namespace {

constexpr std::uint64_t kFixedBytes = std::uint64_t{160} << 20;

// Per pixel at `samples` per pixel, the largest of a render's phases: the figures of docs/memory.md,
// each rounded up from the slope measured between 4096² and 8192².
double bytes_per_pixel(Backend backend, int samples) {
    const double s = samples;
    if (backend == Backend::reference)  // the exact render's image kept; the conformant one's samples, depth, ties
        return samples == 1 ? 13.5 : 4.0 + 8.0 * s + 4.0 + 1.5 * s;
    if (backend == Backend::gl || backend == Backend::ray_cast)  // llvmpipe's colour and depth samples, the resolved target, the image read back
        return samples == 1 ? 12.5 : 11.5 * s + 2.0;
    return 9.0;  // exact: the image, then the image and the PNG encoder's filtered copy of it
}

std::string gigabytes(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GB", static_cast<double>(bytes) / 1e9);
    return text;
}

}  // namespace

std::uint64_t render_peak_bytes(Backend backend, int width, int height, int samples) {
    const double pixels = static_cast<double>(width) * height;
    return kFixedBytes + static_cast<std::uint64_t>(pixels * bytes_per_pixel(backend, samples));
}

std::string render_memory_refusal(Backend backend, int width, int height, int samples) {
    std::uint64_t need = render_peak_bytes(backend, width, height, samples);
    if (need <= kRenderMemoryBudget) return {};
    return "--size " + std::to_string(width) + "x" + std::to_string(height) + " --samples " + std::to_string(samples) +
           ": the " + std::string(backend_name(backend)) + " backend would need " + gigabytes(need) + "; at most " +
           gigabytes(kRenderMemoryBudget) + " (4 GiB, docs/memory.md): a smaller --size or fewer samples fits";
}

}  // namespace phonglab::cli
