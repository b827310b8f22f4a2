// phonglab scene: a scene as JSON with every default filled in.
#pragma once

#include <optional>
#include <string>

#include "phonglab/app/cli/command_line.h"

namespace phonglab::cli {

struct SceneOptions {
    std::optional<std::string> scene_file;  // printed with every default filled in; the default scene when empty
    bool default_scene = false;             // --default: the default scene (the same as no --scene)
};

Command add_scene_command(CLI::App& top);
int scene_command(const SceneOptions& options);

}  // namespace phonglab::cli
