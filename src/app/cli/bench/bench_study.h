// What the bench's parts share: the plan of what is measured, a setting and its row, the progress
// line, the transcript that becomes bench.txt, and the steps bench_command.cpp runs in order:
// what is measured (bench_measure.cpp), how it is timed (bench_timing.cpp), how it is reported
// (bench_report.cpp).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/bench/bench_samples.h"
#include "phonglab/app/cli/bench/bench_command.h"
#include "app/cli/bench/comparison_renderer.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::bench {

struct Plan {
    std::vector<int> sizes;
    std::vector<int> tessellations;
    int frames = 15;     // timed GPU frames per setting, after
    int warmup = 3;      // untimed ones (the first frame, which uploads, is never timed)
    int build_runs = 5;  // mesh builds per N
};

Plan plan_for(const BenchOptions& options);

struct Setting {
    int size;
    LightingModel model;
    ShadingRate rate;
};

const char* model_name(LightingModel model);
std::string setting_name(const Setting& s);

struct Row {
    Setting setting;
    bool ray_cast = false;  // the object ray-cast with no mesh: n and triangles 0, the rate unused
    int n = 0;
    bool is_auto = false;
    std::size_t triangles = 0;
    double build_ms = 0.0, gpu_ms = 0.0, reference_ms = 0.0, exact_ms = 0.0;
    RenderError error;
};

// What the settings' tables measured, kept for the targets and the files.
struct Measured {
    std::vector<Row> rows, auto_rows;
    std::vector<std::pair<int, double>> exact_times;  // size, the exact image's ms
    SamplesStudy samples;
};

// The object alone: overlays are no part of the exact image, so they are neither drawn nor timed.
Scene study_scene(const Scene& base, const Setting& setting, int n);

class Progress {
public:
    explicit Progress(int total) : total_(total), terminal_(isatty(STDERR_FILENO) != 0) {}
    void show(const std::string& what) {
        std::fprintf(stderr, terminal_ ? "\r\033[K[%3d/%3d] %s" : "[%3d/%3d] %s\n", done_, total_,
                     what.c_str());
        std::fflush(stderr);
    }
    void step() { ++done_; }
    void finish() {
        if (terminal_) std::fputs("\r\033[K", stderr);
    }

private:
    int done_ = 0, total_;
    bool terminal_;
};

// printf to stdout and to the transcript (bench.txt).
[[gnu::format(printf, 1, 2)]] void print(const char* format, ...);
std::string& transcript();

// ---- how it is timed (bench_timing.cpp) ----

inline constexpr double kMinTimedMs = 250.0;  // each median fills at least this much time (timing.h)

double gpu_frame_ms(HeadlessRenderer& gpu, const Scene& scene, int width, int height, const Plan& plan);

// What one timed frame draws: with the default options phonglab's own renderer, else the bench's
// comparison renderer.
struct Variant {
    Scene scene;
    DrawOptions options;
    int size;        // the width
    int height = 0;  // 0: size × size
};

struct Renderers {
    HeadlessRenderer& phonglab;
    ComparisonRenderer& comparison;
};

// Each variant's median frame time, measured in turns (medians_in_turns) of enough frames to fill
// kMinTimedMs for the slowest.
std::vector<double> frame_ms_in_turns(Renderers gpu, const std::vector<Variant>& variants, const Plan& plan);

// ---- what is measured (bench_measure.cpp) ----

Row measure(HeadlessRenderer& gpu, const Scene& scene, const Setting& setting, const Image& exact,
            const Plan& plan);
void measure_settings(HeadlessRenderer& gpu, const Scene& base, const Plan& plan, Progress& progress,
                      Measured& measured);

// What the parts of the default scene's frame cost: the frame, then the same frame with one thing
// the scene does not need put back, the plain renderer (all of them), and both flat. All
// timed in turns, so that each ratio is measured under one machine load.
struct FramePart {
    const char* name;
    DrawOptions options;
};

struct FrameParts {
    std::vector<int> tessellations;
    std::vector<std::vector<double>> ms;  // [tessellation][part], the parts in the order of frame_parts()
};

inline constexpr int kFramePartsSize = 800;  // `phonglab render`'s default size

std::vector<FramePart> frame_parts();
FrameParts measure_frame_parts(Renderers gpu, const Scene& base, const Plan& plan, Progress& progress);
// The ray-cast's frames against the auto mesh's in turns, its memory and its error (ray_cast_bench.cpp).
std::string report_ray_cast(Renderers gpu, const Scene& base, const Plan& plan, Progress& progress);
std::string report_highest_n_views(Renderers gpu, const Plan& plan, bool quick, Progress& progress);
std::string report_contexts(const Scene& base, const Plan& plan, Progress& progress);
std::string report_mesh_build(const Plan& plan, Progress& progress);

// ---- how it is reported (bench_report.cpp) ----

void print_header();
void print_row(const Row& r);
std::string csv_of(const std::vector<Row>& rows);
const char* verdict(bool met);
void report_auto(Renderers gpu, const Scene& base, const std::vector<Row>& rows, const Row& automatic,
                 const Plan& plan, Progress& progress);
void print_frame_parts(const FrameParts& measured);
void report_frame_targets(const FrameParts& measured);
int write_results(const std::filesystem::path& out_dir, const Plan& plan, const Measured& measured);

}  // namespace phonglab::bench
