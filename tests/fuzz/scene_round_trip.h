// The property the scene fuzzer checks on any bytes, shared with the Catch test that replays its corpus:
// the loader either refuses the text with a SceneError a user can read, or accepts a scene that passes
// its own checks and comes back exactly through scene_to_json and parse_scene.
#pragma once

#include <string>
#include <string_view>

namespace phonglab::fuzz {

inline constexpr std::string_view kSource = "fuzz.json";  // the source named in every message

// What is wrong with how phonglab handled `text`, or an empty string when nothing is.
std::string scene_round_trip_problem(std::string_view text);

// What is wrong with a refusal's message (it names kSource first and is one line of text without
// control characters), or an empty string.
std::string message_problem(const std::string& message);

}  // namespace phonglab::fuzz
