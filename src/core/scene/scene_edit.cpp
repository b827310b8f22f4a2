#include "phonglab/core/scene/scene_edit.h"

#include "json_pretty.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab {
namespace {

using nlohmann::ordered_json;

ordered_json full_json(const Scene& scene) {
    return ordered_json::parse(scene_to_json(scene));
}

// Every key of a light, as a light that a file lists starts (the default scene's first light).
ordered_json starting_light() {
    Scene one = default_scene();
    one.lights.resize(1);
    return full_json(one)["lights"][0];
}

void merge(ordered_json& into, const ordered_json& was, const ordered_json& now);

// A list of objects (the lights): element by element where the file has as many as before, else
// the whole list, each element as what differs from the light a file's light starts from.
void merge_list(ordered_json& into, const ordered_json& was, const ordered_json& now) {
    bool same_length = into.is_array() && into.size() == now.size() && was.size() == now.size();
    if (!same_length) into = ordered_json::array();
    const ordered_json start = starting_light();
    for (std::size_t i = 0; i < now.size(); ++i) {
        if (!same_length) into.push_back(ordered_json::object());
        merge(into[i], same_length ? was[i] : start, now[i]);
    }
}

// Writes into `into` each value of `now` that differs from `was`, descending into objects and
// lists of objects so that only the changed leaves are written.
void merge(ordered_json& into, const ordered_json& was, const ordered_json& now) {
    if (!into.is_object()) into = ordered_json::object();
    for (const auto& [key, value] : now.items()) {
        const ordered_json* before = was.contains(key) ? &was[key] : nullptr;
        if (before && *before == value) continue;
        static const ordered_json kNothing = ordered_json::object();
        bool list_of_objects = value.is_array() && !value.empty() && value[0].is_object();
        if (value.is_object())
            merge(into[key], before ? *before : kNothing, value);
        else if (list_of_objects)
            merge_list(into[key], before ? *before : ordered_json::array(), value);
        else
            into[key] = value;
    }
}

}  // namespace

std::string edited_scene_json(std::string_view original, const Scene& start, const Scene& now) {
    const ordered_json file = original.find_first_not_of(" \t\r\n") == std::string_view::npos
                                  ? ordered_json::object()
                                  : ordered_json::parse(original);
    ordered_json document = file;
    merge(document, full_json(start), full_json(now));
    return pretty_json(document, NumberText::rounded, &file) + "\n";
}

}  // namespace phonglab
