// How the bench reports: the tables on stdout and in bench.txt, the targets' verdicts, the CSVs and
// the plots.
#include "app/cli/bench/bench_study.h"

#include <cstdarg>
#include <iostream>
#include <sstream>

#include "phonglab/core/exit_status.h"
#include "phonglab/core/image/atomic_file.h"
#include "printf_text.h"
#include "scripts/plot_bench_gp.h"
#include "scripts/plot_frontier_gp.h"

namespace phonglab::bench {
namespace {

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

// sil mean: mismatched pixels over the silhouette's length; sil max: the farthest mismatched pixel
// centre from the true outline (8 means 8 or more).
void print_header() {
    print("%7s %9s %8s %8s %8s %8s %8s %8s %7s %7s %4s %4s %s\n", "N", "triangles", "build ms", "gpu ms",
          "ref ms", "exact ms", "mismatch", "sil mean", "sil max", "mean", "p99", "max", "target");
}

void print_row(const Row& r) {
    std::string n = r.ray_cast ? "ray-cast" : r.is_auto ? "auto " + std::to_string(r.n) : std::to_string(r.n);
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
        out << r.setting.size << ',' << model_name(r.setting.model) << ','
            << (r.ray_cast ? "ray-cast" : shading_rate_name(r.setting.rate)) << ','
            << r.n << ',' << (r.is_auto ? 1 : 0) << ',' << r.triangles << ',' << r.build_ms << ',' << r.gpu_ms
            << ',' << r.reference_ms << ',' << r.exact_ms << ',' << r.error.coverage_mismatch << ','
            << r.error.silhouette_deviation() << ',' << r.error.mean << ',' << r.error.p99 << ','
            << r.error.max << ',' << (meets(r.error) ? 1 : 0) << ',' << r.error.silhouette_max.value_or(-1.0)
            << '\n';
    return out.str();
}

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
        if (same && !r.is_auto && !r.ray_cast && meets(r.error) && (!fastest || r.gpu_ms < fastest->gpu_ms)) fastest = &r;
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

// bench.csv, samples.csv and bench.txt, then the two plots (or how to make them by hand).
int write_results(const std::filesystem::path& out_dir, const Plan& plan, const Measured& measured) {
    std::filesystem::path csv = out_dir / "bench.csv", txt = out_dir / "bench.txt",
                          png = out_dir / "bench.png", samples_csv = out_dir / "samples.csv",
                          frontier_png = out_dir / "frontier.png";
    try {
        write_file_atomically(csv, csv_of(measured.rows));
        write_file_atomically(samples_csv, measured.samples.csv);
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

}  // namespace phonglab::bench
