// S in the viewer: the scene saved without destroying anything. A file the viewer did not write
// since it started (the student's own scene, a shipped example, a file of an earlier session) is
// never overwritten: the scene goes to the first free name beside it, NAME-2.json, NAME-3.json, …,
// and the console says so (from NAME-2.json itself, to NAME-3.json and on: one number, never two). What is written is the loaded file's own text with what changed since
// (scene_edit.h), not every default.
#pragma once

#include <filesystem>
#include <set>
#include <string>

#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// NAME-K.EXT beside `path` (K ≥ 2), a number NAME already ends in replaced: scene.json →
// scene-3.json, scene → scene-3, scene-2.json → scene-3.json.
std::filesystem::path numbered_path(const std::filesystem::path& path, int k);

// Where to save instead of `wanted`: `wanted` itself where the viewer wrote it or nothing is there,
// else the first numbered path that the viewer wrote or where nothing is there.
std::filesystem::path save_path(const std::filesystem::path& wanted,
                                const std::set<std::filesystem::path>& written);

class SceneSaver {
public:
    // `file`: where S saves; `original`: the text the scene was loaded from ("" for the default scene).
    SceneSaver(std::filesystem::path file, std::string original);

    // Writes the scene (atomically) and returns the console line; throws std::runtime_error saying
    // why nothing was written.
    std::string save(const Scene& start, const Scene& now);

private:
    std::filesystem::path file_;
    std::string original_;
    std::set<std::filesystem::path> written_;  // absolute, as the viewer wrote them
};

}  // namespace phonglab::app
