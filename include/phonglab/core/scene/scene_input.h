// The scene a program starts from, and what render and the viewer say of a sample count their GL
// context does not offer: written once for the viewer, the commands and the bench.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "phonglab/core/scene/scene.h"

namespace phonglab {

struct SceneInput {
    Scene scene;
    std::string text;  // the file's text as read (the viewer's S edits it); empty for the default scene
};

// The scene file, or the default scene where there is none. A SceneError is bad input: its message
// goes to stderr and the result is empty, for the caller to return kExitBadInput (exit_status.h).
std::optional<SceneInput> load_scene_or_default(const std::optional<std::string>& file);

// Empty where `offered` has `samples`; else why not, as render and the viewer both say it:
// "ORIGIN: OFFERS 1, 4 samples per pixel" (origin: "--samples 2", "scene.json: /samples: 8").
std::string samples_refusal(int samples, const std::vector<int>& offered, const std::string& origin,
                            const std::string& offers);

}  // namespace phonglab
