#include "app/cli/scene/scene_command.h"

#include <iostream>
#include <memory>

#include "phonglab/core/exit_status.h"
#include "phonglab/core/scene/scene_input.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::cli {

Command add_scene_command(CLI::App& top) {
    auto scene = std::make_shared<SceneOptions>();
    CLI::App* scene_cli = top.add_subcommand("scene", "print a scene as JSON, every key given");
    CLI::Option* scene_file = scene_cli
                                  ->add_option("--scene", scene->scene_file,
                                               "scene file (JSON): printed with its defaults filled in")
                                  ->default_str("the default scene");
    scene_cli->add_flag("--default", scene->default_scene, "the default scene")->excludes(scene_file);
    return {scene_cli, [scene] { return scene_command(*scene); }};
}

int scene_command(const SceneOptions& options) {
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    std::cout << scene_to_json(input->scene);
    return kExitOk;
}

}  // namespace phonglab::cli
