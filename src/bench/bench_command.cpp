// phonglab bench: for each size, lighting model, shading rate and N, the mesh build, the GPU frame
// (EGL or OSMesa), the CPU reference and the exact image, timed, and the render's error against the exact
// one; then the auto N, what the parts of a frame cost against the plain renderer (a straightforward lab solution's), mesh build against memset.
#include "phonglab/bench/bench_command.h"
#include "bench_samples.h"
#include "bench_sweep.h"

#include <unistd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "phonglab/bench/comparison_renderer.h"
#include "phonglab/bench/mesh_build_timing.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/program/exit_status.h"
#include "phonglab/program/scene_input.h"
#include "printf_text.h"
#include "scripts/plot_bench_gp.h"
#include "scripts/plot_frontier_gp.h"
#include "phonglab/program/timing.h"

namespace phonglab::app {
namespace {

struct Plan {
    std::vector<int> sizes;
    std::vector<int> tessellations;
    int frames = 15;     // timed GPU frames per setting, after
    int warmup = 3;      // untimed ones (the first frame, which uploads, is never timed)
    int build_runs = 5;  // mesh builds per N
};

Plan plan_for(const BenchOptions& options) {
    Plan plan;
    if (options.quick)
        plan = {{512}, {4, 8, 16, 32, 64, 128, 256}, 5, 1, 3};
    else
        plan = {{512, 1024}, {4, 8, 16, 32, 64, 128, 256, 512, 1024}, 15, 3, 5};
    if (options.frames > 0) plan.frames = options.frames;
    return plan;
}

struct Setting {
    int size;
    LightingModel model;
    ShadingRate rate;
};

const char* model_name(LightingModel model) {
    return model == LightingModel::phong ? "phong" : "fixed-function";
}
const char* rate_name(ShadingRate rate) {
    return rate == ShadingRate::fragment ? "fragment" : "vertex";
}

std::string setting_name(const Setting& s) {
    return std::to_string(s.size) + "x" + std::to_string(s.size) + " " + model_name(s.model) + " per " +
           rate_name(s.rate);
}

struct Row {
    Setting setting;
    int n = 0;
    bool is_auto = false;
    std::size_t triangles = 0;
    double build_ms = 0.0, gpu_ms = 0.0, reference_ms = 0.0, exact_ms = 0.0;
    RenderError error;
};

// The object alone: overlays are no part of the exact image, so they are neither drawn nor timed.
Scene study_scene(const Scene& base, const Setting& setting, int n) {
    Scene scene = base;
    scene.overlays.normals = false;
    scene.overlays.light_markers = false;
    scene.lighting.model.model = setting.model;
    scene.lighting.shading = setting.rate;
    scene.object.tessellation = n;
    return scene;
}

using bench::escape;

// What the bench prints on stdout, kept to be written to bench.txt as well.
std::string& transcript() {
    static std::string text;
    return text;
}

// printf to stdout and to the transcript.
[[gnu::format(printf, 1, 2)]] void print(const char* format, ...) {
    std::va_list arguments;
    va_start(arguments, format);
    std::string text = vprintf_text(format, arguments);
    va_end(arguments);
    std::fputs(text.c_str(), stdout);
    transcript() += text;
}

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

constexpr double kMinTimedMs = 250.0;  // each median fills at least this much time (timing.h)

double gpu_frame_ms(HeadlessRenderer& gpu, const Scene& scene, int width, int height, const Plan& plan) {
    return frame_median_ms(plan.warmup, plan.frames, kMinTimedMs, [&] { gpu.draw(scene, width, height); });
}

// What one timed frame draws: with the default options phonglab's own renderer, else the bench's
// comparison renderer.
struct Variant {
    Scene scene;
    bench::DrawOptions options;
    int size;
};

struct Renderers {
    HeadlessRenderer& phonglab;
    bench::ComparisonRenderer& comparison;
};

// Each variant's median frame time, measured in turns (medians_in_turns) of enough frames to fill
// kMinTimedMs for the slowest.
std::vector<double> frame_ms_in_turns(Renderers gpu, const std::vector<Variant>& variants, const Plan& plan) {
    constexpr int kTurn = kTurnFrames;
    auto draw = [&](const Variant& v) {
        if (v.options == bench::DrawOptions{})
            return time_ms([&] { gpu.phonglab.draw(v.scene, v.size, v.size); });
        gpu.comparison.set_draw_options(v.options);
        return time_ms([&] { gpu.comparison.draw(v.scene, v.size, v.size); });
    };
    double slowest = 0.01;
    for (const Variant& v : variants) {
        draw(v);
        for (int k = 0; k < plan.warmup; ++k) slowest = std::max(slowest, draw(v));
    }
    int turns = std::max((plan.frames + kTurn - 2) / (kTurn - 1),
                         static_cast<int>(kMinTimedMs / (slowest * (kTurn - 1))));
    std::vector<std::function<double()>> frames;
    for (const Variant& v : variants) frames.push_back([&draw, &v] { return draw(v); });
    return medians_in_turns(std::min(turns, 400), frames);
}

Row measure(HeadlessRenderer& gpu, const Scene& scene, const Setting& setting, const Image& exact,
            const Plan& plan) {
    Row row;
    row.setting = setting;
    row.n = scene.object.tessellation;
    row.build_ms = median_ms(plan.build_runs, [&] {
        Mesh mesh = build_object_mesh(scene.object);
        escape(mesh.vertices.data());
    });
    Mesh mesh = build_object_mesh(scene.object);
    row.triangles = mesh.triangle_count();
    row.error = render_error(gpu.render(scene, setting.size, setting.size), exact,  // this frame uploads
                             exact_outline_distance(scene, setting.size, setting.size));
    row.gpu_ms = gpu_frame_ms(gpu, scene, setting.size, setting.size, plan);
    row.reference_ms =
        time_ms([&] { escape(render_reference(scene, mesh, setting.size, setting.size).image.rgba.data()); });
    return row;
}

// ---- the table and the CSV ----

// sil mean: mismatched pixels over the silhouette's length; sil max: the farthest mismatched pixel
// centre from the true outline (8 means 8 or more).
void print_header() {
    print("%7s %9s %8s %8s %8s %8s %8s %8s %7s %7s %4s %4s %s\n", "N", "triangles", "build ms", "gpu ms",
          "ref ms", "exact ms", "mismatch", "sil mean", "sil max", "mean", "p99", "max", "target");
}

void print_row(const Row& r) {
    std::string n = r.is_auto ? "auto " + std::to_string(r.n) : std::to_string(r.n);
    print("%7s %9zu %8.2f %8.2f %8.1f %8.1f %8zu %8.3f %7.3f %7.3f %4d %4d %s\n", n.c_str(), r.triangles,
          r.build_ms, r.gpu_ms, r.reference_ms, r.exact_ms, r.error.coverage_mismatch,
          r.error.silhouette_deviation(), r.error.silhouette_max.value_or(-1.0), r.error.mean, r.error.p99,
          r.error.max, meets(r.error) ? "meets" : "-");
}

std::string csv_of(const std::vector<Row>& rows) {
    std::ostringstream out;
    out << "size,model,rate,n,auto,triangles,build_ms,gpu_ms,reference_ms,exact_ms,coverage_mismatch,"
           "silhouette_mean_px,mean_error,p99_error,max_error,meets_target,silhouette_max_px\n";
    for (const Row& r : rows)
        out << r.setting.size << ',' << model_name(r.setting.model) << ',' << rate_name(r.setting.rate) << ','
            << r.n << ',' << (r.is_auto ? 1 : 0) << ',' << r.triangles << ',' << r.build_ms << ',' << r.gpu_ms
            << ',' << r.reference_ms << ',' << r.exact_ms << ',' << r.error.coverage_mismatch << ','
            << r.error.silhouette_deviation() << ',' << r.error.mean << ',' << r.error.p99 << ','
            << r.error.max << ',' << (meets(r.error) ? 1 : 0) << ',' << r.error.silhouette_max.value_or(-1.0)
            << '\n';
    return out.str();
}

// ---- the targets ----

const char* verdict(bool met) {
    return met ? "met" : "NOT met";
}

// The auto row against the fastest fixed N of the same setting that meets the error target, the two
// timed again in turns.
void report_auto(Renderers gpu, const Scene& base, const std::vector<Row>& rows, const Row& automatic,
                 const Plan& plan, Progress& progress) {
    const Row* fastest = nullptr;
    for (const Row& r : rows) {
        bool same = r.setting.size == automatic.setting.size && r.setting.model == automatic.setting.model &&
                    r.setting.rate == automatic.setting.rate;
        if (same && !r.is_auto && meets(r.error) && (!fastest || r.gpu_ms < fastest->gpu_ms)) fastest = &r;
    }
    print("  auto, %s: N = %d, silhouette within %.3f px, mean %.3f/255: %s the error target",
          setting_name(automatic.setting).c_str(), automatic.n, automatic.error.silhouette_max.value_or(-1.0),
          automatic.error.mean, meets(automatic.error) ? "meets" : "does NOT meet");
    if (!fastest) {
        print("; no fixed N measured meets it\n");
        return;
    }
    const Setting& s = automatic.setting;
    progress.show(setting_name(s) + ": auto against N = " + std::to_string(fastest->n));
    std::vector<double> ms = frame_ms_in_turns(
        gpu,
        {{study_scene(base, s, automatic.n), {}, s.size}, {study_scene(base, s, fastest->n), {}, s.size}},
        plan);
    double ratio = ms[0] / ms[1];
    print(
        "; %.2f ms = %.2fx the fastest N that meets it (N = %d, %.2f ms; timed in turns) [target <= 1.1x: "
        "%s]\n",
        ms[0], ratio, fastest->n, ms[1], verdict(meets(automatic.error) && ratio <= 1.1));
}

// What the parts of the default scene's frame cost: the frame, then the same frame with one thing
// the scene does not need put back, the plain renderer (all of them), and both flat. All
// timed in turns, so that each ratio is measured under one machine load.
struct FramePart {
    const char* name;
    bench::DrawOptions options;
};

struct FrameParts {
    std::vector<int> tessellations;
    std::vector<std::vector<double>> ms;  // [tessellation][part], the parts in the order of frame_parts()
};

constexpr int kFramePartsSize = 800;  // `phonglab render`'s default size

std::vector<FramePart> frame_parts() {
    const bench::DrawOptions plain = bench::DrawOptions::plain();
    bench::DrawOptions plain_flat = plain;
    plain_flat.flat_colour = true;
    return {
        {"phonglab's frame", {}},
        {"  - cluster culling (GL's back-face test alone)", {.cull_clusters = false}},
        {"  + back faces drawn (no culling)", {.cull_back_faces = false}},
        {"  + one program for every scene", {.one_program = true}},
        {"  + unindexed (one buffer of corners)", {.indexed = false}},
        {"  + the mesh uploaded every frame", {.upload_every_frame = true}},
        {"the plain renderer (all three of: no culling, one program, unindexed)", plain},
        {"phonglab's frame, flat colour", {.flat_colour = true}},
        {"the plain renderer, flat colour", plain_flat},
    };
}

FrameParts measure_frame_parts(Renderers gpu, const Scene& base, const Plan& plan, Progress& progress) {
    FrameParts result{{64, 256}, {}};
    for (int n : result.tessellations) {
        progress.show("frame parts at N = " + std::to_string(n));
        Scene scene = base;
        scene.object.tessellation = n;
        std::vector<Variant> variants;
        for (const FramePart& part : frame_parts()) variants.push_back({scene, part.options, kFramePartsSize});
        result.ms.push_back(frame_ms_in_turns(gpu, variants, plan));
        progress.step();
    }
    return result;
}

void print_frame_parts(const FrameParts& measured) {
    const std::vector<FramePart> parts = frame_parts();
    const std::vector<int>& tessellations = measured.tessellations;
    const std::vector<std::vector<double>>& ms = measured.ms;
    constexpr int kSize = kFramePartsSize;
    print("\nframe parts, the default scene at %dx%d (medians; ratio to phonglab's frame)\n", kSize, kSize);
    print("%-72s", "");
    for (int n : tessellations) print("   N = %-4d ratio", n);
    print("\n");
    for (std::size_t p = 0; p < parts.size(); ++p) {
        print("%-72s", parts[p].name);
        for (std::size_t t = 0; t < tessellations.size(); ++t)
            print(" %7.2f ms %5.2f", ms[t][p], ms[t][p] / ms[t][0]);
        print("\n");
    }
}

void report_frame_targets(const FrameParts& measured) {
    for (std::size_t t = 0; t < measured.tessellations.size(); ++t) {
        const std::vector<double>& m = measured.ms[t];
        double frame = m[0], unculled = m[2], plain_ms = m[6], flat = m[7], plain_flat_ms = m[8];
        int n = measured.tessellations[t];
        print(
            "  culling, N = %d: %.2f ms against the plain renderer's %.2f ms: %.2f of the time [target <= 0.33: "
            "%s]; culling alone: %.2f of the same frame with back faces drawn (docs/speed-vs-accuracy.md: why not a third)\n",
            n, frame, plain_ms, frame / plain_ms, verdict(frame <= plain_ms / 3.0), frame / unculled);
        print(
            "  flat colour, N = %d: per-fragment %.2f ms, flat %.2f ms: %.2fx [target <= 2x: %s]; the plain "
            "renderer: %.2fx\n",
            n, frame, flat, frame / flat, verdict(frame <= 2.0 * flat), plain_ms / plain_flat_ms);
    }
}

// The default scene's frame through each headless context this build has, in three rounds (one
// context at a time: each loads GL for itself), so that both see the same drift of the machine's load.
std::string report_contexts(const Scene& base, const Plan& plan, Progress& progress) {
    std::vector<HeadlessContext> built;
    for (HeadlessContext context : {HeadlessContext::egl, HeadlessContext::osmesa})
        if (context_built(context)) built.push_back(context);
    std::vector<std::vector<double>> rounds(built.size());
    std::vector<std::string> renderers(built.size());
    progress.show("the frame through each headless context");
    for (int round = 0; round < 3; ++round)
        for (std::size_t c = 0; c < built.size(); ++c) {
            HeadlessRenderer gpu(built[c]);
            renderers[c] = gpu.gl_renderer() + ", " + gpu.platform();
            rounds[c].push_back(gpu_frame_ms(gpu, base, kFramePartsSize, kFramePartsSize, plan));
        }
    progress.step();
    std::string report;
    for (std::size_t c = 0; c < built.size(); ++c) {
        std::sort(rounds[c].begin(), rounds[c].end());
        char line[400];
        std::snprintf(line, sizeof line, "  frame through %s, the default scene at %dx%d: %.2f ms (median of 3 rounds; %s)\n",
                      context_name(built[c]).c_str(), kFramePartsSize, kFramePartsSize, rounds[c][1],
                      renderers[c].c_str());
        report += line;
    }
    return report;
}

// The build at N = 1024 against a memset of its bytes (mesh_build_timing.h), on fresh pages
// and on reused memory.
std::string report_mesh_build(const Plan& plan, Progress& progress) {
    constexpr int kN = 1024;
    progress.show("mesh build N = 1024 against memset");
    const int runs = 3 * plan.build_runs;
    bench::MeshBuildTiming fresh = bench::time_mesh_build(kN, bench::Memory::fresh, runs);
    bench::MeshBuildTiming reused = bench::time_mesh_build(kN, bench::Memory::reused, runs);
    progress.step();
    char line[400];
    std::snprintf(
        line, sizeof line,
        "  mesh build, N = %d (%zu bytes): fresh memory %.1f ms vs memset %.1f ms = %.2fx; reused memory "
        "%.2f ms vs %.2f ms = %.2fx [target <= 2x: %s]\n",
        kN, fresh.bytes, fresh.build_ms, fresh.memset_ms, fresh.build_ms / fresh.memset_ms, reused.build_ms,
        reused.memset_ms, reused.build_ms / reused.memset_ms,
        verdict(fresh.build_ms <= 2.0 * fresh.memset_ms && reused.build_ms <= 2.0 * reused.memset_ms));
    return line;
}

// gnuplot with a script of scripts/ (embedded), told where the CSV is and where the PNG goes, and
// `variables` (gnuplot statements) before it.
bool plot(const char* script, const std::filesystem::path& csv, const std::filesystem::path& png,
          const std::string& variables) {
    for (const std::string& path : {csv.string(), png.string()})
        if (path.find('\'') != std::string::npos) {
            std::cerr << "phonglab bench: not plotting: the path " << path << " holds a quote\n";
            return false;
        }
    // gnuplot writes beside the PNG, renamed over it once complete: no torn bench.png.
    const std::filesystem::path partial = png.string() + ".partial";
    std::FILE* gnuplot = popen("gnuplot", "w");
    if (!gnuplot) return false;
    std::fprintf(gnuplot, "csv = '%s'\npng = '%s'\n%s\n%s", csv.c_str(), partial.c_str(), variables.c_str(),
                 script);
    bool plotted = pclose(gnuplot) == 0;
    std::error_code error;
    if (plotted) std::filesystem::rename(partial, png, error);
    if (plotted && !error) return true;
    std::filesystem::remove(partial, error);
    return false;
}

}  // namespace

int bench_command(const BenchOptions& options, const ViewerFramesTable& viewer_frames_table) {
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    Scene base = input->scene;
    base.samples = 1;  // the tables are at one sample per pixel; the samples axis tries each count itself
    std::filesystem::path out_dir = options.out_dir;
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) {
        std::cerr << "phonglab bench: cannot create " << out_dir << ": " << error.message() << "\n";
        return kExitFailure;
    }
    const Plan plan = plan_for(options);
    const int viewer_frames = options.frames > 0 ? options.frames : 40;
    if (options.viewer_frames) {
        try {
            HeadlessRenderer gpu(options.context ? *parse_context(*options.context) : context_from_environment());
            std::printf("GPU frames: %s (%s), %s\n%s", gpu.gl_renderer().c_str(), gpu.gl_version().c_str(),
                        gpu.platform().c_str(), viewer_frames_table(gpu, base, viewer_frames).c_str());
            return kExitOk;
        } catch (const std::exception& failure) {
            std::cerr << "phonglab bench: " << failure.what() << "\n";
            return kExitFailure;
        }
    }
    const int settings = static_cast<int>(plan.sizes.size()) * 4;
    Progress progress(settings * (static_cast<int>(plan.tessellations.size()) + 2) + 5);
    std::vector<Row> rows, auto_rows;
    std::vector<std::pair<int, double>> exact_times;
    SamplesStudy samples;
    // First, while the heap is small: the fresh-memory measurement needs blocks that come from mmap.
    const std::string mesh_build = report_mesh_build(plan, progress);
    try {
        HeadlessRenderer gpu(options.context ? *parse_context(*options.context) : context_from_environment());
        print("GPU frames: %s (%s), %s\n", gpu.gl_renderer().c_str(), gpu.gl_version().c_str(),
              gpu.platform().c_str());
        bench::ComparisonRenderer comparison(gpu);
        Renderers renderers{gpu, comparison};
        for (int size : plan.sizes)
            for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function})
                for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex}) {
                    Setting setting{size, model, rate};
                    std::string name = setting_name(setting);
                    progress.show(name + ": exact image");
                    Image exact;
                    double exact_ms =
                        time_ms([&] { exact = render_exact(study_scene(base, setting, 0), size, size); });
                    exact_times.push_back({size, exact_ms});
                    progress.step();
                    print("\n%s (exact image %.0f ms)\n", name.c_str(), exact_ms);
                    print_header();
                    for (int n : plan.tessellations) {
                        progress.show(name + ": N = " + std::to_string(n));
                        rows.push_back(measure(gpu, study_scene(base, setting, n), setting, exact, plan));
                        rows.back().exact_ms = exact_ms;
                        print_row(rows.back());
                        std::fflush(stdout);
                        progress.step();
                    }
                    progress.show(name + ": auto");
                    Scene automatic = study_scene(base, setting, kAutoTessellation);
                    automatic.object = resolved_object(automatic, size, size);
                    rows.push_back(measure(gpu, automatic, setting, exact, plan));
                    rows.back().is_auto = true;
                    rows.back().exact_ms = exact_ms;
                    auto_rows.push_back(rows.back());
                    print_row(rows.back());
                    progress.step();
                }
        const FrameParts parts = measure_frame_parts(renderers, base, plan, progress);
        print_frame_parts(parts);
        progress.show("viewer-like frames");
        print("%s", viewer_frames_table(gpu, base, viewer_frames).c_str());
        print(
            "\ntargets (docs/speed-vs-accuracy.md; error target: silhouette within 0.5 px (sil max) and mean error <= "
            "1/255)\n");
        for (const Row& r : auto_rows) report_auto(renderers, base, rows, r, plan, progress);
        report_frame_targets(parts);
        print("%s", report_sweep(gpu, options.quick).c_str());
        samples = study_samples(gpu, base, gpu.offered_sample_counts(), options.quick,
                                [&](const std::string& what) { progress.show(what); });
        progress.step();
        print("%s", samples.text.c_str());
    } catch (const std::exception& failure) {
        progress.finish();
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
    print("%s", mesh_build.c_str());
    try {
        print("%s", report_contexts(base, plan, progress).c_str());
    } catch (const std::exception& failure) {
        progress.finish();
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
    for (auto [size, ms] : exact_times)
        if (size == 512) {
            print("  exact image, 512x512, one core: %.0f ms [target <= 2000 ms: %s]\n", ms,
                  verdict(ms <= 2000.0));
            break;
        }
    progress.finish();

    std::filesystem::path csv = out_dir / "bench.csv", txt = out_dir / "bench.txt",
                          png = out_dir / "bench.png", samples_csv = out_dir / "samples.csv",
                          frontier_png = out_dir / "frontier.png";
    try {
        write_file_atomically(csv, csv_of(rows));
        write_file_atomically(samples_csv, samples.csv);
        write_file_atomically(txt, transcript());
    } catch (const std::exception& failure) {
        std::cerr << "phonglab bench: " << failure.what() << "\n";
        return kExitFailure;
    }
    std::printf("\nthe tables: %s\nCSV: %s, %s\n", txt.c_str(), csv.c_str(), samples_csv.c_str());
    std::string size_words;
    for (int size : plan.sizes) {
        if (!size_words.empty()) size_words += ' ';
        size_words += std::to_string(size);
    }
    if (plot(plot_bench_gp_source, csv, png, "sizes = '" + size_words + "'"))
        std::printf("plot: %s\n", png.c_str());
    else
        std::printf(
            "no plot: gnuplot (Debian: gnuplot-nox) failed or is missing; by hand: gnuplot -e \"csv='%s'; "
            "png='%s'\" scripts/plot_bench.gp\n",
            csv.c_str(), png.c_str());
    if (plot(plot_frontier_gp_source, samples_csv, frontier_png, ""))
        std::printf("plot: %s\n", frontier_png.c_str());
    else
        std::printf(
            "no plot of the frontier; by hand: gnuplot -e \"csv='%s'; png='%s'\" scripts/plot_frontier.gp\n",
            samples_csv.c_str(), frontier_png.c_str());
    return kExitOk;
}

}  // namespace phonglab::app
