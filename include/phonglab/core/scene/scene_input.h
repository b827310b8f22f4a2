// The scene a program starts from: the file given, or the default scene; written once for the
// viewer, the commands and the bench.
#pragma once

#include <optional>
#include <string>

#include "phonglab/core/scene/scene.h"

namespace phonglab {

struct SceneInput {
    Scene scene;
    std::string text;  // the file's text as read (the viewer's S edits it); empty for the default scene
};

// The scene file, or the default scene where there is none. A SceneError is bad input: its message
// goes to stderr and the result is empty, for the caller to return kExitBadInput (exit_status.h).
std::optional<SceneInput> load_scene_or_default(const std::optional<std::string>& file);

}  // namespace phonglab
