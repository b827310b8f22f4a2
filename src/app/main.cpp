// phonglab: the viewer, and the render / inspect / compare / bench / scene / verify commands. Each
// command's room adds its subcommand with its options (src/app/cli/COMMAND/); main parses, says
// where a misplaced argument belongs, and runs the one command given, or the viewer. Every option
// belongs to one command and stands after it (the viewer's stand before any command), so each
// command's --help lists all of its options.
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli/compare/compare_options.h"
#include "app/cli/inspect/inspect_options.h"
#include "app/cli/render/render_options.h"
#include "app/cli/scene/scene_command.h"
#include "app/cli/verify/verify_options.h"
#include "app/viewer/viewer.h"
#include "phonglab/app/cli/bench/bench_command.h"
#include "phonglab/app/cli/command_line.h"
#include "phonglab/core/exit_status.h"

int main(int argc, char** argv) {
    using namespace phonglab;
    CLI::App top{"phonglab: Phong lighting on the lab's egg, with every GPU image checked against a CPU reference"};
    top.require_subcommand(0, 1);
    top.option_defaults()->always_capture_default();  // every --help shows each option's default
    top.allow_extras();  // inherited by the commands: misplaced_argument() reports what no one took

    // The viewer: phonglab with no command.
    app::ViewerOptions viewer;
    top.add_option("--scene", viewer.scene_file, "scene file (JSON) for the viewer")
        ->check(CLI::ExistingFile)
        ->default_str("the default scene");

    const std::vector<cli::Command> commands = {
        cli::add_render_command(top),  bench::add_bench_command(top), cli::add_verify_command(top),
        cli::add_compare_command(top), cli::add_scene_command(top),   cli::add_inspect_command(top),
    };
    try {
        top.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        int status = top.exit(error);
        return status == 0 ? kExitOk : kExitBadInput;
    }
    std::vector<const CLI::App*> subcommands;
    for (const cli::Command& command : commands) subcommands.push_back(command.app);
    if (auto misplaced = cli::misplaced_argument(top, subcommands)) {
        std::cerr << *misplaced << "\n";
        return kExitBadInput;
    }
    for (const cli::Command& command : commands)
        if (*command.app) return command.run();
    return app::viewer_command(viewer);
}
