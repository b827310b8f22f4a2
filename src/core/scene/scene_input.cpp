#include "phonglab/core/scene/scene_input.h"

#include <iostream>

#include "phonglab/core/scene/scene_json.h"

namespace phonglab {

std::optional<SceneInput> load_scene_or_default(const std::optional<std::string>& file) {
    SceneInput input{default_scene(), {}};
    try {
        if (file) {
            input.text = load_scene_text(*file);
            input.scene = parse_scene(input.text, *file);
        }
    } catch (const SceneError& error) {
        std::cerr << error.what() << "\n";
        return std::nullopt;
    }
    return input;
}

}  // namespace phonglab
