// Arguments in the wrong place, said where they belong: CLI11 alone says only "not expected".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace phonglab::app {

// After `cli.parse` with allow_extras: the message for the first argument out of place, or nullopt
// when every argument is where it belongs. `cli`'s own options are the viewer's; `commands` are its
// subcommands. Each option belongs to one command and stands after it: an option of the viewer
// before a command, or of another command, is out of place.
std::optional<std::string> misplaced_argument(const CLI::App& cli,
                                              const std::vector<const CLI::App*>& commands);

}  // namespace phonglab::app
