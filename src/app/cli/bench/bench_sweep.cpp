#include "bench_sweep.h"

#include <cstdio>
#include <string>

#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/sweep/verification_sweep.h"
#include "printf_text.h"
#include "phonglab/app/cli/bench/timing.h"

namespace phonglab::bench {
std::string report_sweep(HeadlessRenderer& gpu, bool quick) {
    std::string text;
    const int count = quick ? 8 : 24, max_side = quick ? 192 : 384, frames = quick ? 5 : 15;
    constexpr int kLadder[] = {8, 16, 32, 64, 128, 256, 512, 1024};  // fixed N tried, fastest first
    int views = 0, outline = 0, mean = 0, both = 0, unmet_by_ladder = 0;
    double worst_mean = 0.0, worst_outline = 0.0, auto_ms = 0.0, fastest_ms = 0.0;
    GpuRender render = [&](const Scene& scene, int w, int h) { return gpu.render(scene, w, h); };
    for (int k = 0; k < count; ++k) {
        SweepCase c = sweep_case(1, k, max_side);
        if (c.scene.object.shape != Shape::egg) continue;
        SweepResult r = check_case(c, render);
        ++views;
        outline += r.meets_outline();
        mean += r.meets_mean();
        both += r.meets_outline() && r.meets_mean();
        worst_mean = std::max(worst_mean, r.error.mean);
        worst_outline = std::max(worst_outline, r.error.silhouette_max.value_or(0.0));
        // The smallest fixed N of the ladder that meets the target here: its frame is the fastest that does.
        Image exact = render_exact(c.scene, c.width, c.height);
        OutlineDistance distance = exact_outline_distance(c.scene, c.width, c.height);
        Scene fixed = c.scene;
        bool found = false;
        for (int n : kLadder) {
            fixed.object.tessellation = n;
            if ((found = meets(render_error(gpu.render(fixed, c.width, c.height), exact, distance)))) break;
        }
        if (!found) {
            ++unmet_by_ladder;
            continue;
        }
        gpu.draw(c.scene, c.width, c.height);  // uploads happen outside the timing
        auto_ms += median_ms(frames, [&] { gpu.draw(c.scene, c.width, c.height); });
        gpu.draw(fixed, c.width, c.height);
        fastest_ms += median_ms(frames, [&] { gpu.draw(fixed, c.width, c.height); });
    }
    text +=
        printf_text("\nthe accuracy sweep (phonglab verify; seed 1, %d egg views of %d, sizes 64 to %d)\n",
                    views, count, max_side);
    text += printf_text(
        "  auto meets the outline target (<= 0.5 px) in %d of %d, the mean (<= 1/255) in %d, both in %d\n",
        outline, views, mean, both);
    text += printf_text("  worst: mean %.3f/255, outline %.3f px\n", worst_mean, worst_outline);
    if (views > unmet_by_ladder)
        text += printf_text(
            "  frame time summed over the %d views where a fixed N meets it: auto %.2f ms, the fastest fixed "
            "N meeting it (of 8 ... 1024) %.2f ms: %.2fx\n",
            views - unmet_by_ladder, auto_ms, fastest_ms, fastest_ms > 0.0 ? auto_ms / fastest_ms : 0.0);
    if (unmet_by_ladder > 0)
        text += printf_text("  %d views where no N of 8 ... 1024 meets the target\n", unmet_by_ladder);
    return text;
}

}  // namespace phonglab::bench
