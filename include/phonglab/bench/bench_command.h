// `phonglab bench`: the speed/accuracy study (docs/speed-vs-accuracy.md) — every tessellation, shading rate, lighting
// model and size timed and measured against the exact image; a table, a CSV and a plot.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "phonglab/core/scene/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::app {

struct BenchOptions {
    bool quick = false;                     // fewer N, one size, fewer frames: within 2 minutes on 2 cores
    bool viewer_frames = false;             // only the table of viewer-like frames (ViewerFramesTable)
    std::optional<std::string> scene_file;  // the default scene when empty
    std::string out_dir = "bench-results";  // bench.csv and bench.png go here
    int frames = 0;                         // timed GPU frames per setting; 0: 15 (5 with --quick)
    std::optional<std::string> context;     // egl | osmesa; empty: PHONGLAB_CONTEXT, else egl
};

// The table of viewer-like frames: the viewer's own frame timed in `gpu`'s context over `frames`
// frames each (the viewer's bench_viewer.h), handed in as the GPU is handed to the sweep, so that the
// bench stays below the programs that use it.
using ViewerFramesTable = std::function<std::string(HeadlessRenderer& gpu, const Scene& scene, int frames)>;

// Returns the exit status (exit_status.h): 0 when it ran, whatever the targets say.
int bench_command(const BenchOptions& options, const ViewerFramesTable& viewer_frames_table);

}  // namespace phonglab::app
