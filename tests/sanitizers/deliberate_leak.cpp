// A program that leaks on purpose, for the asan preset's test that LeakSanitizer still reports
// phonglab's own leaks while the system libraries' are suppressed. It first draws a frame through a
// headless context, so that Mesa makes in this process the allocations it never frees, then loses
// one image of phonglab's. With --no-leak it loses nothing: the suppressions must then cover
// everything that is left, and the run exits 0.
#include <cstdio>
#include <cstring>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace {

// A 32×32 RGBA image (the Image and its 4096 bytes of pixels), reachable from nothing once this returns.
void leak_an_image_on_purpose() {
    static phonglab::Image* volatile kept = nullptr;  // volatile: the allocation is not optimised away
    kept = new phonglab::Image(32, 32);
    kept = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
    const bool leak = !(argc > 1 && std::strcmp(argv[1], "--no-leak") == 0);
    try {
        phonglab::HeadlessRenderer gpu;
        phonglab::Image frame = gpu.render(phonglab::default_scene(), 64, 64);
        std::printf("drew a %dx%d frame through %s\n", frame.width, frame.height, gpu.platform().c_str());
    } catch (const std::exception& error) {
        std::printf("PHONGLAB-SKIPPED: no headless context: %s\n", error.what());
        return 77;
    }
    if (leak) leak_an_image_on_purpose();
    return 0;
}
