#include "phonglab/core/scene/scene_input.h"

#include <algorithm>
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

std::string samples_refusal(int samples, const std::vector<int>& offered, const std::string& origin,
                            const std::string& offers) {
    if (std::find(offered.begin(), offered.end(), samples) != offered.end()) return {};
    std::string counts;
    for (int count : offered) counts += (counts.empty() ? "" : ", ") + std::to_string(count);
    return origin + ": " + offers + " " + counts + " samples per pixel";
}

}  // namespace phonglab
