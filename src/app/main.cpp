// phonglab: the viewer, and the render / compare / bench / scene subcommands. One block per command:
// its options struct, its CLI11 subcommand with one line per option, and its call at the end. Every
// option belongs to one command and stands after it (the viewer's stand before any command), so each
// command's --help lists all of its options; one out of place is an error saying where it belongs.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"
#include "cli/commands.h"
#include "cli/inspect_command.h"
#include "cli/verify.h"
#include "phonglab/bench/bench_command.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/program/exit_status.h"
#include "viewer/bench_viewer.h"
#include "viewer/viewer.h"

int main(int argc, char** argv) {
    using namespace phonglab::app;
    CLI::App cli{
        "phonglab: Phong lighting on the lab's egg, with every GPU image checked against a CPU reference"};
    cli.require_subcommand(0, 1);
    cli.option_defaults()->always_capture_default();  // every --help shows each option's default
    cli.allow_extras();  // inherited by the commands: misplaced_argument() reports what no one took

    // The viewer: phonglab with no command.
    ViewerOptions viewer;
    cli.add_option("--scene", viewer.scene_file, "scene file (JSON) for the viewer")
        ->check(CLI::ExistingFile)
        ->default_str("the default scene");

    // --context's default (commands.cpp): PHONGLAB_CONTEXT where set, else EGL where built, else OSMesa.
    const std::optional<phonglab::HeadlessContext> built = phonglab::default_context();
    const std::string default_context =
        "PHONGLAB_CONTEXT, else " + (built ? phonglab::context_name(*built) : std::string("none built"));

    RenderOptions render;
    std::string size = "800x800";
    CLI::App* render_cli = cli.add_subcommand("render", "render a scene to a PNG file without a window");
    render_cli->add_option("--scene", render.scene_file, "scene file (JSON)")
        ->default_str("the default scene");
    render_cli
        ->add_option("--backend", render.backend,
                     "gl (GL shaders, headless), reference (CPU rasterizer), exact (ray-cast analytic "
                     "surface, object only)")
        ->check(CLI::IsMember({"gl", "reference", "exact"}));
    render_cli->add_option("--context", render.context, "the gl backend's headless context: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(default_context);
    render_cli->add_option("--size", size, "WxH, each in [1, 16384]");
    render_cli->add_option("-o,--output", render.output, "the PNG to write; alpha is coverage")
        ->default_str(default_output("BACKEND"));
    render_cli
        ->add_option("--samples", render.samples,
                     "samples per pixel, over the scene's: gl multisamples, exact averages rays")
        ->check(CLI::Range(1, 256))
        ->default_str("the scene's, 1 by default");
    render_cli
        ->add_option("--term", render.term,
                     "draw one term alone, scaled to be seen (the scale is printed): ambient, diffuse, "
                     "specular, attenuation, n-dot-l")
        ->check(CLI::IsMember({"ambient", "diffuse", "specular", "attenuation", "n-dot-l"}))
        ->default_str("none: the colour");
    render_cli
        ->add_option("--frames", render.frames,
                     "also print the median time of K frames after a warm-up (0: none)")
        ->check(CLI::Range(0, 100000));
    render_cli
        ->add_option("--subpixel-bits", render.subpixel_bits,
                     "reference: the GL_SUBPIXEL_BITS its conformant ties (OUT.conformant.png) allow for")
        ->check(CLI::Range(4, 16))
        ->default_str("4, the least GL allows");

    BenchOptions bench;
    CLI::App* bench_cli =
        cli.add_subcommand("bench", "the speed/accuracy study: time and error for each N, rate, model, size");
    bench_cli->add_flag("--quick", bench.quick,
                        "fewer N, one size, fewer frames (within 2 minutes on 2 cores)");
    bench_cli->add_flag("--viewer-frames", bench.viewer_frames,
                        "only the table of viewer-like frames (still, colour step, drags, help on and off)");
    bench_cli->add_option("--scene", bench.scene_file, "scene file (JSON)")->default_str("the default scene");
    bench_cli->add_option("--out", bench.out_dir, "folder for bench.txt, bench.csv and bench.png");
    bench_cli->add_option("--frames", bench.frames, "timed GPU frames per setting")
        ->check(CLI::Range(1, 100000))
        ->default_str("15, 5 with --quick");
    bench_cli->add_option("--context", bench.context, "the headless context of the GPU frames: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(default_context);

    VerifyOptions verify;
    CLI::App* verify_cli = cli.add_subcommand(
        "verify", "the seeded sweep: GPU vs reference and auto N vs exact over random scenes and views");
    verify_cli->add_option("--count", verify.count, "views to try")->check(CLI::Range(1, 1000000));
    verify_cli->add_option("--seed", verify.seed, "the sweep's seed");
    verify_cli->add_option("--max-side", verify.max_side, "largest width or height")
        ->check(CLI::Range(64, 4096));
    verify_cli->add_option("--out", verify.out_dir, "folder for the failing cases' scene files")
        ->default_str("none: the table only");
    std::string verify_level;
    verify_cli->add_option("--level", verify_level, "the match's level: exact or conformant")
        ->check(CLI::IsMember({"exact", "conformant"}))
        ->default_str("exact on llvmpipe, else conformant");

    CompareOptions compare;
    CLI::App* compare_cli =
        cli.add_subcommand("compare", "check two renders of one scene against each other");
    compare_cli->add_option("A", compare.a, "first PNG (e.g. the GPU render)")->required();
    compare_cli->add_option("B", compare.b, "second PNG (e.g. the reference render)")->required();
    compare_cli->add_option("--heatmap", compare.heatmap, "write a PNG of the differences")
        ->default_str("none");
    compare_cli
        ->add_option("--ties", compare.ties,
                     "B's depth ties decided the other way (the .ties.png render --backend reference wrote)")
        ->default_str("none");
    std::string compare_level;
    compare_cli->add_option("--level", compare_level, "the match's level: exact or conformant")
        ->check(CLI::IsMember({"exact", "conformant"}))
        ->default_str("from the images: exact for llvmpipe's, else conformant");

    SceneOptions scene;
    CLI::App* scene_cli = cli.add_subcommand("scene", "print a scene as JSON, every key given");
    CLI::Option* scene_file = scene_cli
                                  ->add_option("--scene", scene.scene_file,
                                               "scene file (JSON): printed with its defaults filled in")
                                  ->default_str("the default scene");
    scene_cli->add_flag("--default", scene.default_scene, "the default scene")->excludes(scene_file);

    InspectOptions inspect;
    CLI::App* inspect_cli = cli.add_subcommand(
        "inspect", "the lighting equation at one pixel, term by term, beside the GPU, reference and exact colours");
    inspect_cli->add_option("--pixel", inspect.pixel, "X,Y: the pixel, row 0 at the top")->required();
    inspect_cli->add_option("--scene", inspect.scene_file, "scene file (JSON)")->default_str("the default scene");
    inspect_cli->add_option("--size", inspect.size, "WxH of the image the pixel is in, each in [1, 16384]");
    inspect_cli->add_flag("--json", inspect.json, "print JSON: colour, gpu, base, lights[].contribution, ...");
    inspect_cli->add_option("--context", inspect.context, "the GPU's headless context: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(default_context);

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        int status = cli.exit(error);
        return status == 0 ? kExitOk : kExitBadInput;
    }
    if (auto misplaced =
            misplaced_argument(cli, {render_cli, bench_cli, verify_cli, compare_cli, scene_cli, inspect_cli})) {
        std::cerr << *misplaced << "\n";
        return kExitBadInput;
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
    if (*bench_cli) return bench_command(bench, report_viewer_frames);
    if (*verify_cli) {
        if (!verify_level.empty()) verify.level = phonglab::parse_level(verify_level);
        return verify_command(verify);
    }
    if (*compare_cli) {
        if (!compare_level.empty()) compare.level = phonglab::parse_level(compare_level);
        return compare_command(compare);
    }
    if (*scene_cli) return scene_command(scene);
    if (*inspect_cli) return inspect_command(inspect);
    return viewer_command(viewer);
}
