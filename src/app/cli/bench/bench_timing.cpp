// How the bench times: the plan of sizes, N and frames, and each frame's median measured in turns
// so that every ratio is taken under one machine load.
#include "app/cli/bench/bench_study.h"

#include <algorithm>
#include <functional>

#include "phonglab/app/cli/bench/timing.h"

namespace phonglab::bench {

Plan plan_for(const BenchOptions& options) {
    Plan plan;
    if (options.quick)
        plan = {{512}, {4, 8, 16, 32, 64, 128, 256}, 5, 1, 3};
    else
        plan = {{512, 1024}, {4, 8, 16, 32, 64, 128, 256, 512, 1024}, 15, 3, 5};
    if (options.frames > 0) plan.frames = options.frames;
    return plan;
}

double gpu_frame_ms(HeadlessRenderer& gpu, const Scene& scene, int width, int height, const Plan& plan) {
    return frame_median_ms(plan.warmup, plan.frames, kMinTimedMs, [&] { gpu.draw(scene, width, height); });
}

std::vector<double> frame_ms_in_turns(Renderers gpu, const std::vector<Variant>& variants, const Plan& plan) {
    constexpr int kTurn = kTurnFrames;
    auto draw = [&](const Variant& v) {
        if (v.options == DrawOptions{} || v.options == DrawOptions{.ray_cast = true}) {
            gl::Renderer& renderer = gpu.phonglab.renderer();
            renderer.set_object_drawing(v.options.ray_cast ? gl::ObjectDrawing::ray_cast : gl::ObjectDrawing::mesh);
            double ms = time_ms([&] { gpu.phonglab.draw(v.scene, v.size, v.height > 0 ? v.height : v.size); });
            renderer.set_object_drawing(gl::ObjectDrawing::mesh);
            return ms;
        }
        gpu.comparison.set_draw_options(v.options);
        return time_ms([&] { gpu.comparison.draw(v.scene, v.size, v.height > 0 ? v.height : v.size); });
    };
    double slowest = 0.01;
    for (const Variant& v : variants) {
        draw(v);
        for (int k = 0; k < plan.warmup; ++k) slowest = std::max(slowest, draw(v));
    }
    int turns = std::max((plan.frames + kTurn - 2) / (kTurn - 1),
                         static_cast<int>(kMinTimedMs / (slowest * (kTurn - 1))));
    std::vector<std::function<double()>> frames;
    for (const Variant& v : variants) frames.push_back([&draw, &v] { return draw(v); });
    return medians_in_turns(std::min(turns, 400), frames);
}

}  // namespace phonglab::bench
