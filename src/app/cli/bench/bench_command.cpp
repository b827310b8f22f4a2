// phonglab bench: for each size, lighting model, shading rate and N, the mesh build, the GPU frame
// (EGL or OSMesa), the CPU reference and the exact image, timed, and the render's error against the
// exact one; then the auto N, the parts of a frame against the plain renderer (a straightforward lab
// solution's), the viewer's frames, the sweep, the samples study and the mesh build against memset.
#include "phonglab/app/cli/bench/bench_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/bench/bench_study.h"
#include "app/cli/bench/bench_sweep.h"
#include "app/cli/bench/viewer_frames_bench.h"
#include "phonglab/app/cli/bench/timing.h"
#include "phonglab/core/exit_status.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/scene/scene_input.h"

namespace phonglab::bench {
namespace {

// --viewer-frames: that table alone.
int viewer_frames_only(const BenchOptions& options, const Scene& base, int frames) {
    try {
        HeadlessRenderer gpu(options.context ? *parse_context(*options.context) : context_from_environment());
        std::printf("GPU frames: %s (%s), %s\n%s", gpu.gl_renderer().c_str(), gpu.gl_version().c_str(),
                    gpu.platform().c_str(), report_viewer_frames(gpu, base, frames).c_str());
        return kExitOk;
    } catch (const std::exception& failure) {
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace

cli::Command add_bench_command(CLI::App& top) {
    auto bench = std::make_shared<BenchOptions>();
    CLI::App* bench_cli =
        top.add_subcommand("bench", "the speed/accuracy study: time and error for each N, rate, model, size");
    bench_cli->add_flag("--quick", bench->quick, "fewer N, one size, fewer frames (within 2 minutes on 2 cores)");
    bench_cli->add_flag("--viewer-frames", bench->viewer_frames,
                        "only the table of viewer-like frames (still, colour step, drags, help on and off)");
    bench_cli->add_option("--scene", bench->scene_file, "scene file (JSON)")->default_str("the default scene");
    bench_cli->add_option("--out", bench->out_dir, "folder for bench.txt, bench.csv and bench.png");
    bench_cli->add_option("--frames", bench->frames, "timed GPU frames per setting")
        ->check(CLI::Range(1, 100000))
        ->default_str("15, 5 with --quick");
    bench_cli->add_option("--context", bench->context, "the headless context of the GPU frames: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(cli::default_context_text());
    return {bench_cli, [bench] { return bench_command(*bench); }};
}

int bench_command(const BenchOptions& options) {
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    Scene base = input->scene;
    base.samples = 1;  // the tables are at one sample per pixel; the samples axis tries each count itself
    std::filesystem::path out_dir = options.out_dir;
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) {
        std::cerr << "phonglab bench: cannot create " << out_dir << ": " << error.message() << "\n";
        return kExitFailure;
    }
    const Plan plan = plan_for(options);
    const int viewer_frames = options.frames > 0 ? options.frames : 40;
    if (options.viewer_frames) return viewer_frames_only(options, base, viewer_frames);
    const int sizes = static_cast<int>(plan.sizes.size()), settings = sizes * 2 * 3;  // models × rates
    // Each setting's exact image, N and auto; each size and model's ray-cast row; the rest.
    Progress progress(settings * (static_cast<int>(plan.tessellations.size()) + 2) + sizes * 2 + 5);
    Measured measured;
    // First, while the heap is small: the fresh-memory measurement needs blocks that come from mmap.
    const std::string mesh_build = report_mesh_build(plan, progress);
    try {
        HeadlessRenderer gpu(options.context ? *parse_context(*options.context) : context_from_environment());
        print("GPU frames: %s (%s), %s\n", gpu.gl_renderer().c_str(), gpu.gl_version().c_str(),
              gpu.platform().c_str());
        ComparisonRenderer comparison(gpu);
        Renderers renderers{gpu, comparison};
        measure_settings(gpu, base, plan, progress, measured);
        const FrameParts parts = measure_frame_parts(renderers, base, plan, progress);
        print_frame_parts(parts);
        progress.show("viewer-like frames");
        print("%s", report_viewer_frames(gpu, base, viewer_frames).c_str());
        print(
            "\ntargets (docs/speed-vs-accuracy.md; error target: silhouette within 0.5 px (sil max) and mean error <= "
            "1/255)\n");
        for (const Row& r : measured.auto_rows) report_auto(renderers, base, measured.rows, r, plan, progress);
        report_frame_targets(parts);
        print("%s", report_ray_cast(renderers, base, plan, progress).c_str());
        print("%s", report_highest_n_views(renderers, plan, options.quick, progress).c_str());
        print("%s", report_sweep(gpu, options.quick).c_str());
        measured.samples = study_samples(gpu, base, gpu.offered_sample_counts(), options.quick,
                                [&](const std::string& what) { progress.show(what); });
        progress.step();
        print("%s", measured.samples.text.c_str());
    } catch (const std::exception& failure) {
        progress.finish();
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
    print("%s", mesh_build.c_str());
    try {
        print("%s", report_contexts(base, plan, progress).c_str());
    } catch (const std::exception& failure) {
        progress.finish();
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
    for (auto [size, ms] : measured.exact_times)
        if (size == 512) {
            print("  exact image, 512x512, one core: %.0f ms [target <= 2000 ms: %s]\n", ms,
                  verdict(ms <= 2000.0));
            break;
        }
    progress.finish();

    return write_results(out_dir, plan, measured);
}

}  // namespace phonglab::bench
