// The outline band's error against the area-sampled truth (the exact image at 8 times the size, each
// 8 × 8 block averaged), for the default scene without overlays: the auto N and fixed ones, at 1 and
// 4 samples per pixel. Usage: phonglab_outline_band_bench [SIZE ...] (default 256 512).
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "phonglab/core/render/area_truth.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/headless/headless_renderer.h"

namespace {

using namespace phonglab;

Scene base_scene() {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.overlays.normals = false;
    return scene;
}

// One row: N (0 for auto) and its band error at 1 and at 4 samples.
void print_row(HeadlessRenderer& gpu, const Image& truth, int size, int n) {
    double rmse[2] = {0.0, 0.0};
    int resolved[2] = {n, n};
    const int samples[2] = {1, 4};
    for (int k = 0; k < 2; ++k) {
        Scene scene = base_scene();
        scene.samples = samples[k];
        scene.object.tessellation = n == 0 ? kAutoTessellation : n;
        resolved[k] = resolved_object(scene, size, size).tessellation;
        rmse[k] = outline_band_error(gpu.render(scene, size, size), truth).rmse;
    }
    std::printf("| %s%d / %d | %.1f/255 | %.1f/255 | %.2f |\n", n == 0 ? "auto " : "", resolved[0], resolved[1],
                rmse[0], rmse[1], rmse[1] / rmse[0]);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes;
    for (int k = 1; k < argc; ++k) sizes.push_back(std::atoi(argv[k]));
    if (sizes.empty()) sizes = {256, 512};
    HeadlessRenderer gpu;
    for (int size : sizes) {
        Image truth = area_truth(base_scene(), size, size);
        std::printf("\n%dx%d, band %zu pixels\n| N (1 / 4 samples) | 1 sample | 4 samples | 4 over 1 |\n"
                    "| --- | ---: | ---: | ---: |\n",
                    size, size, outline_band_error(truth, truth).pixels);
        Scene one_sample = base_scene();
        const int auto_one = resolved_object(one_sample, size, size).tessellation;  // auto at 1 sample
        for (int n : {0, auto_one, 48, 64, 72, 84, 96, 128, 256}) print_row(gpu, truth, size, n);
    }
}
