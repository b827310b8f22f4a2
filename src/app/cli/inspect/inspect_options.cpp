#include "app/cli/inspect/inspect_options.h"

#include <memory>

namespace phonglab::cli {

Command add_inspect_command(CLI::App& top) {
    auto inspect = std::make_shared<InspectOptions>();
    CLI::App* inspect_cli = top.add_subcommand(
        "inspect", "the lighting equation at one pixel, term by term, beside the GPU, reference and exact colours");
    inspect_cli->add_option("--pixel", inspect->pixel, "X,Y: the pixel, row 0 at the top")->required();
    inspect_cli->add_option("--scene", inspect->scene_file, "scene file (JSON)")->default_str("the default scene");
    inspect_cli->add_option("--size", inspect->size, "WxH of the image the pixel is in, each in [1, 16384]");
    inspect_cli->add_flag("--json", inspect->json, "print JSON: colour, gpu, base, lights[].contribution, ...");
    inspect_cli->add_option("--context", inspect->context, "the GPU's headless context: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(default_context_text());
    return {inspect_cli, [inspect] { return inspect_command(*inspect); }};
}

}  // namespace phonglab::cli
