// phonglab: the viewer, and the render / compare / scene subcommands (DESIGN.md "Command line").
#include <iostream>

#include <CLI/CLI.hpp>

#include "bench.h"
#include "commands.h"
#include "verify.h"
#include "viewer.h"

int main(int argc, char** argv) {
    using namespace phonglab::app;
    CLI::App cli{"phonglab: Phong lighting on the lab's egg, with every GPU image checked against a CPU reference"};
    cli.require_subcommand(0, 1);

    ViewerOptions viewer;
    cli.add_option("--scene", viewer.scene_file, "scene file (JSON) for the viewer")->check(CLI::ExistingFile);

    RenderOptions render;
    std::string size = "800x800";
    CLI::App* render_cli = cli.add_subcommand("render", "render a scene to a PNG file without a window");
    render_cli->add_option("--scene", render.scene_file, "scene file (JSON); the default scene when left out");
    render_cli->add_option("--backend", render.backend,
                           "gl (GL shaders, headless), reference (CPU rasterizer), exact (ray-cast analytic surface, object only)")
        ->check(CLI::IsMember({"gl", "reference", "exact"}));
    render_cli->add_option("--context", render.context, "the gl backend's headless context: egl (default) or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}));
    render_cli->add_option("--size", size, "WxH, e.g. 800x800");
    render_cli->add_option("-o,--output", render.output, "the PNG to write");
    render_cli->add_option("--frames", render.frames, "also print the median time of K frames after a warm-up")
        ->check(CLI::Range(1, 100000));

    BenchOptions bench;
    CLI::App* bench_cli = cli.add_subcommand("bench", "the speed/accuracy study: time and error for each N, rate, model, size");
    bench_cli->add_flag("--quick", bench.quick, "fewer N, one size, fewer frames (within 2 minutes on 2 cores)");
    bench_cli->add_option("--scene", bench.scene_file, "scene file (JSON); the default scene when left out");
    bench_cli->add_option("--out", bench.out_dir, "folder for bench.csv and bench.png (default bench-results)");
    bench_cli->add_option("--frames", bench.frames, "timed GPU frames per setting (default 15, 5 with --quick)")
        ->check(CLI::Range(1, 100000));
    bench_cli->add_option("--context", bench.context, "the headless context of the GPU frames: egl (default) or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}));

    VerifyOptions verify;
    CLI::App* verify_cli =
        cli.add_subcommand("verify", "the seeded sweep: GPU vs reference and auto N vs exact over random scenes and views");
    verify_cli->add_option("--count", verify.count, "views to try (default 60)")->check(CLI::Range(1, 1000000));
    verify_cli->add_option("--seed", verify.seed, "the sweep's seed (default 1)");
    verify_cli->add_option("--max-side", verify.max_side, "largest width or height (default 1024)")
        ->check(CLI::Range(64, 4096));
    verify_cli->add_option("--out", verify.out_dir, "folder for the failing cases' scene files");

    CompareOptions compare;
    CLI::App* compare_cli = cli.add_subcommand("compare", "check two renders of one scene against each other");
    compare_cli->add_option("A", compare.a, "first PNG (e.g. the GPU render)")->required();
    compare_cli->add_option("B", compare.b, "second PNG (e.g. the reference render)")->required();
    compare_cli->add_option("--heatmap", compare.heatmap, "write a PNG of the differences");
    compare_cli->add_option("--ties", compare.ties,
                            "B's depth ties decided the other way (the .ties.png render --backend reference wrote)");

    bool print_default = false;
    CLI::App* scene_cli = cli.add_subcommand("scene", "print a scene as JSON");
    scene_cli->add_flag("--default", print_default, "the default scene")->required();

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        int status = cli.exit(error);
        return status == 0 ? kExitOk : kExitBadInput;
    }

    if (*render_cli) {
        auto parsed = parse_size(size);
        if (!parsed) {
            std::cerr << "phonglab render: --size " << size << ": expected WxH, each in [1, 16384]\n";
            return kExitBadInput;
        }
        render.width = parsed->first;
        render.height = parsed->second;
        return render_command(render);
    }
    if (*compare_cli) return compare_command(compare);
    if (*bench_cli) return bench_command(bench);
    if (*verify_cli) return verify_command(verify);
    if (*scene_cli) return print_default_scene_command();
    return viewer_command(viewer);
}
