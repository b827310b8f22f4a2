#include "verify.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "commands.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/sweep/verification_sweep.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/program/timing.h"

namespace phonglab::app {
namespace {

struct Row {
    int index;
    SweepCase sweep_case;
    SweepResult result;
};

std::string percent(std::size_t part, std::size_t whole) {
    char text[64];
    std::snprintf(text, sizeof text, "%zu / %zu (%.1f %%)", part, whole, whole ? 100.0 * part / whole : 0.0);
    return text;
}

// The median time of one auto estimate at 1024² over the sweep's first cases (egg scenes only).
double median_estimate_ms(const std::vector<Row>& rows) {
    std::vector<double> times;
    for (const Row& row : rows)
        if (row.result.egg) times.push_back(time_ms([&] { estimate_tessellation(row.sweep_case.scene, 1024, 1024); }));
    return times.empty() ? 0.0 : median(std::move(times));
}

// The level from the renderer (llvmpipe: exact, else conformant) unless --level forced one, with
// the context's subpixel bits and whether it offers 4 samples per pixel.
SweepContext sweep_context(const HeadlessRenderer& renderer, const std::optional<MatchLevel>& forced) {
    SweepContext context;
    context.level = forced ? *forced : level_for_renderer(renderer.gl_renderer());
    context.subpixel_bits = std::max(renderer.subpixel_bits(), kLeastSubpixelBits);
    std::vector<int> offered = renderer.offered_sample_counts();
    context.four_samples = std::find(offered.begin(), offered.end(), 4) != offered.end() &&
                           reference_positions_differ(renderer.sample_positions(4), 4).empty();
    return context;
}

// The multisampled egg views' outline band against the area-sampled truth: how many keep within
// 20 % of N = 256, the mean of the two RMSEs and the worst ratio.
void print_band_summary(const std::vector<Row>& rows) {
    std::size_t views = 0, held = 0;
    double auto_sum = 0.0, fine_sum = 0.0;
    const Row* worst = nullptr;
    auto ratio = [](const OutlineBandCheck& b) { return b.auto_rmse / std::max(b.fine_rmse, 1e-9); };
    for (const Row& row : rows) {
        const std::optional<OutlineBandCheck>& band = row.result.band;
        if (!band || band->pixels == 0) continue;
        ++views;
        held += band->holds();
        auto_sum += band->auto_rmse, fine_sum += band->fine_rmse;
        if (!worst || ratio(*band) > ratio(*worst->result.band)) worst = &row;
    }
    std::printf("auto N at several samples, egg views against the area-sampled truth  %zu\n", views);
    std::printf("  outline band within 20 %% of N = 256's  %s\n", percent(held, views).c_str());
    if (!worst) return;
    std::printf("  band RMSE, mean over the views  auto %.2f/255, N = 256 %.2f/255\n", auto_sum / views,
                fine_sum / views);
    const OutlineBandCheck& b = *worst->result.band;
    std::printf("  worst ratio  %.2f (%.2f/255 against %.2f/255, %zu band pixels)  case %d (N = %d): %s\n",
                ratio(b), b.auto_rmse, b.fine_rmse, b.pixels, worst->index, worst->result.n,
                describe_case(worst->sweep_case).c_str());
}

}  // namespace

int verify_command(const VerifyOptions& options) {
    if (options.count < 1 || options.max_side < 64) {
        std::cerr << "phonglab verify: --count must be at least 1 and --max-side at least 64\n";
        return kExitBadInput;
    }
    HeadlessRenderer renderer;
    GpuRender gpu = [&](const Scene& scene, int w, int h) { return renderer.render(scene, w, h); };
    SweepContext context = sweep_context(renderer, options.level);
    std::vector<Row> rows;
    for (int k = 0; k < options.count; ++k) {
        SweepCase c = sweep_case(options.seed, k, options.max_side);
        std::cerr << "case " << k << ": " << describe_case(c) << "\n";
        rows.push_back({k, c, check_case(c, gpu, context)});
    }
    std::size_t skipped = 0;
    for (const Row& row : rows) skipped += row.result.multisample_skipped;

    std::size_t eggs = 0, matched = 0, multisampled = 0, multisampled_matched = 0, outline = 0, mean = 0,
                both = 0, empty = 0, unreachable = 0, nothing = 0;
    const Row *worst_mean = nullptr, *worst_outline = nullptr;
    for (const Row& row : rows) {
        const SweepResult& r = row.result;
        matched += r.holds(r.gpu_vs_reference);
        nothing += r.nothing_to_see(r.gpu_vs_reference);
        multisampled += r.multisampled_vs_reference.has_value();
        multisampled_matched += r.multisampled_vs_reference && r.holds(*r.multisampled_vs_reference);
        if (!r.egg) continue;
        ++eggs;
        outline += r.meets_outline();
        mean += r.meets_mean();
        both += r.meets_outline() && r.meets_mean();
        empty += r.exact_covered > 0 && r.gpu_covered == 0;
        unreachable += !r.target_predicted;
        if (!worst_mean || r.error.mean > worst_mean->result.error.mean) worst_mean = &row;
        if (!worst_outline ||
            r.error.silhouette_max.value_or(0.0) > worst_outline->result.error.silhouette_max.value_or(0.0))
            worst_outline = &row;
    }
    std::printf("GL context: %s\n", renderer.offers().c_str());
    std::printf("seed %llu, %d views, sizes 64 to %d\n", static_cast<unsigned long long>(options.seed),
                options.count, options.max_side);
    std::printf("the match at the %s level%s\n", level_name(context.level).c_str(),
                options.level ? " (--level)" : "");
    std::printf("GPU matches the reference         %s\n", percent(matched, rows.size()).c_str());
    std::printf("  of those, nothing drawn by GPU, reference or exact  %zu\n", nothing);
    std::printf("  and at 4 samples per pixel      %s\n",
                percent(multisampled_matched, multisampled).c_str());
    if (skipped > 0)
        std::printf("  4-sample checks skipped         %zu (this GL context does not offer 4 samples per pixel at the "
                    "reference's positions)\n",
                    skipped);
    std::printf("auto N, egg views                 %zu\n", eggs);
    std::printf("  outline within 1/2 px           %s\n", percent(outline, eggs).c_str());
    std::printf("  mean <= 1/255                   %s\n", percent(mean, eggs).c_str());
    std::printf("  both (the target)               %s\n", percent(both, eggs).c_str());
    std::printf("  empty where the exact image is not  %zu\n", empty);
    std::printf("  predicted out of reach (N 2048) %zu\n", unreachable);
    if (worst_mean)
        std::printf("worst mean     %.3f/255  case %d (N = %d): %s\n", worst_mean->result.error.mean,
                    worst_mean->index, worst_mean->result.n, describe_case(worst_mean->sweep_case).c_str());
    if (worst_outline)
        std::printf("worst outline  %.3f px   case %d (N = %d): %s\n",
                    worst_outline->result.error.silhouette_max.value_or(0.0), worst_outline->index,
                    worst_outline->result.n, describe_case(worst_outline->sweep_case).c_str());
    print_band_summary(rows);
    std::printf("auto estimate at 1024x1024: median %.2f ms over the egg views\n", median_estimate_ms(rows));

    for (const Row& row : rows)
        if (row.result.egg && !row.result.target_predicted)
            std::printf("out of reach (predicted) case %d: %s; N = %d; outline %.3f px, mean %.3f/255\n",
                        row.index, describe_case(row.sweep_case).c_str(), row.result.n,
                        row.result.error.silhouette_max.value_or(0.0), row.result.error.mean);
    bool failed = false;
    for (const Row& row : rows) {
        const SweepResult& r = row.result;
        if (r.passes()) continue;
        failed = true;
        char name[96];
        std::snprintf(name, sizeof name, "case-%d-%dx%d.json", row.index, row.sweep_case.width,
                      row.sweep_case.height);
        std::printf("FAIL case %d: %s; N = %d; GPU vs reference %s%s; outline %.3f px, mean %.3f/255",
                    row.index, describe_case(row.sweep_case).c_str(), r.n,
                    r.holds(r.gpu_vs_reference) ? "match" : "DIFFER",
                    !r.multisampled_vs_reference            ? ""
                    : r.holds(*r.multisampled_vs_reference) ? ", at 4 samples match"
                                                            : ", at 4 samples DIFFER",
                    r.error.silhouette_max.value_or(0.0), r.error.mean);
        if (options.out_dir) {
            try {
                std::filesystem::create_directories(*options.out_dir);
                std::filesystem::path path = std::filesystem::path(*options.out_dir) / name;
                write_file_atomically(path, scene_to_json(row.sweep_case.scene));
                std::printf(" -> phonglab render --scene %s --size %dx%d", path.string().c_str(),
                            row.sweep_case.width, row.sweep_case.height);
            } catch (const std::exception& error) {
                std::cerr << "phonglab verify: not saved: " << error.what() << "\n";
                return kExitBadInput;
            }
        }
        std::printf("\n");
    }
    return failed ? kExitFailure : kExitOk;
}

}  // namespace phonglab::app
