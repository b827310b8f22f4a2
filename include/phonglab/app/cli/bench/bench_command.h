// `phonglab bench`: the speed/accuracy study (docs/speed-vs-accuracy.md) — every tessellation, shading rate, lighting
// model and size timed and measured against the exact image; a table, a CSV and a plot.
#pragma once

#include <optional>
#include <string>

#include "phonglab/app/cli/command_line.h"

namespace phonglab::bench {

struct BenchOptions {
    bool quick = false;                     // fewer N, one size, fewer frames: within 2 minutes on 2 cores
    bool viewer_frames = false;             // only the table of viewer-like frames (viewer_frames_bench.h)
    std::optional<std::string> scene_file;  // the default scene when empty
    std::string out_dir = "bench-results";  // bench.csv and bench.png go here
    int frames = 0;                         // timed GPU frames per setting; 0: 15 (5 with --quick)
    std::optional<std::string> context;     // egl | osmesa; empty: PHONGLAB_CONTEXT, else egl
};

// Adds `bench` to `cli`, with one line per option.
cli::Command add_bench_command(CLI::App& top);

int bench_command(const BenchOptions& options);

}  // namespace phonglab::bench
