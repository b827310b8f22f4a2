// verify's table: how often the GPU matches the reference and the auto N meets the error target over
// the sweep's views, the worst cases, and the outline band at several samples.
#pragma once

#include <string>
#include <vector>

#include "app/cli/verify/verify_options.h"
#include "phonglab/core/sweep/verification_sweep.h"

namespace phonglab::cli {

struct Row {
    int index;
    SweepCase sweep_case;
    SweepResult result;
};

void print_verify_table(const std::vector<Row>& rows, const std::string& offers, const VerifyOptions& options,
                        MatchLevel level);

}  // namespace phonglab::cli
