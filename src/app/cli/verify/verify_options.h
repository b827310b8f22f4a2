// `phonglab verify`: the seeded sweep of verification_sweep.h, run long — a table of how often the GPU
// matches the reference and the auto N meets the error target, the worst cases, and each failing case
// written as a scene file that `phonglab render` reproduces.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "phonglab/app/cli/command_line.h"
#include "phonglab/core/image/match_level.h"

namespace phonglab::cli {

struct VerifyOptions {
    int count = 60;
    std::uint64_t seed = 1;
    int max_side = 1024;                 // sizes run from 64² up to this
    std::optional<std::string> out_dir;  // failing cases go here as case-K-WxH.json
    std::optional<MatchLevel> level;     // --level; empty: exact on llvmpipe, else conformant
};

Command add_verify_command(CLI::App& top);

// 0 when every case passed, 1 when any failed (the table says which), 2 on bad input.
int verify_command(const VerifyOptions& options);

}  // namespace phonglab::cli
