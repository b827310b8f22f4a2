// phonglab compare: whether two renders of one scene match, at the level the images call for.
#pragma once

#include <optional>
#include <string>

#include "phonglab/app/cli/command_line.h"
#include "phonglab/core/image/match_level.h"

namespace phonglab::cli {

struct CompareOptions {
    std::string a, b;
    std::optional<std::string> heatmap;
    std::optional<std::string> ties;  // B's depth ties decided the other way (render --backend reference)
    std::optional<MatchLevel> level;  // --level; empty: from the images' records (match_level.h)
};

Command add_compare_command(CLI::App& top);
int compare_command(const CompareOptions& options);

}  // namespace phonglab::cli
