// A scene file edited rather than rewritten: what its author wrote stays as it was written, and
// only what changed since it was loaded is written into it.
#pragma once

#include <string>
#include <string_view>

#include "phonglab/core/scene/scene.h"

namespace phonglab {

// The text of a scene file that holds `now`, made from `original` (the text `start` was parsed
// from; "" or "{}" for the default scene): the original's keys in its order with its values, except
// each value that differs between `start` and `now`, which is replaced (or added, in the file's
// layout). A key the original left out stays out unless its value changed. A light list the original
// left out is written light by light, each with the keys that differ from the light a file's light
// starts from. Numbers are written rounded to 15 significant digits, in their shortest form
// (NumberText::rounded in json_pretty.h), so parse_scene of the result equals `now` to 15 digits.
// Throws SceneError where `now` is not a valid scene.
std::string edited_scene_json(std::string_view original, const Scene& start, const Scene& now);

}  // namespace phonglab
