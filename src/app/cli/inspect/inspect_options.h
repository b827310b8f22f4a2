// phonglab inspect: the lighting equation at one pixel, term by term, beside what the GPU, the
// reference and the exact surface put there (docs/commands.md).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "phonglab/app/cli/command_line.h"

namespace phonglab::cli {

struct InspectOptions {
    std::optional<std::string> scene_file;  // the default scene when empty
    std::string pixel;                      // "X,Y", row 0 at the top
    std::string size = "800x800";
    bool json = false;
    std::optional<std::string> context;  // the GPU's headless context: egl | osmesa
};
Command add_inspect_command(CLI::App& top);
int inspect_command(const InspectOptions& options);

// "X,Y" → x, y, each a non-negative integer; nullopt for anything else.
std::optional<std::pair<int, int>> parse_pixel(const std::string& text);

}  // namespace phonglab::cli
