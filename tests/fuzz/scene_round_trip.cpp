// parse_scene, scene_problem and scene_to_json held to their headers' promises on arbitrary input.
#include "scene_round_trip.h"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::fuzz {
namespace {

bool is_control(unsigned char byte) {
    return byte < 0x20 || byte == 0x7f;
}

// Where the first C0, DEL or C1 control character (U+0080..U+009F, two bytes in UTF-8) starts.
std::size_t first_control(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        auto byte = static_cast<unsigned char>(text[i]);
        auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0u;
        if (is_control(byte) || (byte == 0xc2 && next >= 0x80 && next <= 0x9f)) return i;
    }
    return std::string::npos;
}

}  // namespace

// A message is printed to a terminal as one line: a newline or an escape sequence taken from the
// file would break it, or worse, drive the terminal.
std::string message_problem(const std::string& message) {
    if (!message.starts_with(std::string(kSource) + ": "))
        return "the message does not start with the source: " + message;
    std::size_t control = first_control(message);
    if (control == std::string::npos) return {};
    auto byte = static_cast<unsigned char>(message[control]);
    unsigned code_point = byte == 0xc2 ? static_cast<unsigned char>(message[control + 1]) : byte;
    char code[8];
    std::snprintf(code, sizeof code, "U+%04X", code_point);
    std::string shown = message;
    std::replace_if(
        shown.begin(), shown.end(), [](char c) { return is_control(static_cast<unsigned char>(c)); }, '?');
    return "the message holds the control character " + std::string(code) + " (shown as ?): " + shown;
}

std::string scene_round_trip_problem(std::string_view text) {
    Scene scene;
    try {
        scene = parse_scene(text, kSource);
    } catch (const SceneError& error) {
        return message_problem(error.what());
    } catch (const std::exception& error) {
        return std::string("parse_scene threw something other than a SceneError: ") + error.what();
    }
    if (std::string problem = scene_problem(scene); !problem.empty())
        return "parse_scene accepted a scene that scene_problem refuses: " + problem;

    std::string written;
    Scene again;
    try {
        written = scene_to_json(scene);
        again = parse_scene(written, "written");
    } catch (const std::exception& error) {
        return std::string("an accepted scene does not write and load back: ") + error.what();
    }
    if (!(again == scene)) return "the written scene loads back different:\n" + written;
    if (scene_to_json(again) != written) return "writing the loaded-back scene gives other text:\n" + written;
    return {};
}

}  // namespace phonglab::fuzz
