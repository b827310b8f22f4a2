// What the commands' rooms share: a command as main.cpp dispatches it, the sizes they parse, the
// default of --context they show, and arguments out of place said where they belong (CLI11 alone
// says only "not expected").
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace phonglab::cli {

// A command of the command line: its CLI11 subcommand (the viewer's is the top-level app), and what
// it runs once the command line is parsed, returning the exit status (exit_status.h).
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

// "WxH" → width, height in [1, 16384]; nullopt for anything else.
std::optional<std::pair<int, int>> parse_size(const std::string& text);

// --context's default as --help shows it: PHONGLAB_CONTEXT where set, else EGL where built, else OSMesa.
std::string default_context_text();

// After `cli.parse` with allow_extras: the message for the first argument out of place, or nullopt
// when every argument is where it belongs. `cli`'s own options are the viewer's; `commands` are its
// subcommands. Each option belongs to one command and stands after it: an option of the viewer
// before a command, or of another command, is out of place.
std::optional<std::string> misplaced_argument(const CLI::App& cli,
                                              const std::vector<const CLI::App*>& commands);

}  // namespace phonglab::cli
