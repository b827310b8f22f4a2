// The scene file: JSON load, validation with the JSON pointer of every bad value, and atomic save.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_error.h"

namespace phonglab {

inline constexpr std::size_t kMaxSceneFileBytes = 1 << 20;

// Every key is optional (a missing one keeps the default scene's value); an unknown key, a wrong
// type or a value outside its range throws SceneError naming `source` and the JSON pointer.
Scene parse_scene(std::string_view json_text, std::string_view source);

// The JSON pointers of every value a valid scene file's text writes, down to its leaves
// ("/lights/1/diffuse/0", "/material/shininess"; an empty object or array as itself): what the
// viewer's panel marks as written rather than filled in from the default. Empty for "".
std::vector<std::string> scene_file_pointers(std::string_view json_text);

// Every key, pretty-printed; parse_scene(scene_to_json(s)) == s. A scene with a scene_problem()
// throws SceneError: its file could not be loaded back.
std::string scene_to_json(const Scene& scene);

// Reads and parses a file (at most kMaxSceneFileBytes); a missing file, a directory or an
// unreadable one throws SceneError too.
Scene load_scene(const std::filesystem::path& path);

// The file's text as load_scene reads it, with the same limits and errors (for parse_scene, and for
// editing the file's own text: scene_edit.h).
std::string load_scene_text(const std::filesystem::path& path);

// Writes the scene atomically (temporary file, then rename): on failure the old file is intact
// and std::runtime_error says why (SceneError, naming the path, for a scene with a scene_problem()).
void save_scene(const std::filesystem::path& path, const Scene& scene);

// The first problem with a scene built in code (the same checks parse_scene makes), with its JSON
// pointer, or an empty string when there is none.
std::string scene_problem(const Scene& scene);

}  // namespace phonglab
