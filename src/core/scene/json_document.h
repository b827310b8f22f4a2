// A JSON text read into a document the scene reader walks, with errors a user can act on: the line
// and column of a syntax error, the pointer of a number too large for a double or of a repeated key.
// Private to phonglab_core.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace phonglab {

inline constexpr std::size_t kMaxJsonDepth = 64;  // a scene nests 4 deep; this keeps every walk short

// Throws SceneError "<source>: syntax error at line L, column C: <reason>" for text that is not JSON,
// and scene_check::Problem (with the pointer) for 1e999, a repeated key, or nesting past kMaxJsonDepth.
nlohmann::json parse_json_document(std::string_view text, std::string_view source);

// The value as JSON for a message, cut short past a few dozen characters.
std::string json_preview(const nlohmann::json& value);

}  // namespace phonglab
