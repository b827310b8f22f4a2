// `phonglab bench`: the speed/accuracy study (docs/speed-vs-accuracy.md) — every tessellation, shading rate, lighting
// model and size timed and measured against the exact image; a table, a CSV and a plot.
#pragma once

#include <optional>
#include <string>

namespace phonglab::app {

struct BenchOptions {
    bool quick = false;                     // fewer N, one size, fewer frames: within 2 minutes on 2 cores
    bool viewer_frames = false;             // only the table of viewer-like frames (bench_viewer.h)
    std::optional<std::string> scene_file;  // the default scene when empty
    std::string out_dir = "bench-results";  // bench.csv and bench.png go here
    int frames = 0;                         // timed GPU frames per setting; 0: 15 (5 with --quick)
    std::optional<std::string> context;     // egl | osmesa; empty: PHONGLAB_CONTEXT, else egl
};

// Returns the exit status (commands.h): 0 when it ran, whatever the targets say.
int bench_command(const BenchOptions& options);

}  // namespace phonglab::app
