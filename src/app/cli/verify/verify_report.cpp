#include "app/cli/verify/verify_report.h"

#include <algorithm>
#include <cstdio>

#include "phonglab/app/cli/bench/timing.h"
#include "phonglab/core/render/auto_tessellation.h"

namespace phonglab::cli {
namespace {

std::string percent(std::size_t part, std::size_t whole) {
    char text[64];
    std::snprintf(text, sizeof text, "%zu / %zu (%.1f %%)", part, whole, whole ? 100.0 * part / whole : 0.0);
    return text;
}

// The median time of one auto estimate at 1024² over the sweep's first cases (egg scenes only).
double median_estimate_ms(const std::vector<Row>& rows) {
    std::vector<double> times;
    for (const Row& row : rows)
        if (row.result.egg) times.push_back(bench::time_ms([&] { estimate_tessellation(row.sweep_case.scene, 1024, 1024); }));
    return times.empty() ? 0.0 : bench::median(std::move(times));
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

// The ray-cast object against the exact image, every view (egg and sphere), with its worst figures.
void print_ray_cast_summary(const std::vector<Row>& rows) {
    std::size_t views = 0, held = 0;
    double worst_mean = 0.0, worst_outline = 0.0;
    for (const Row& row : rows) {
        const std::optional<RenderError>& e = row.result.ray_cast_error;
        if (!e) continue;
        ++views;
        held += row.result.ray_cast_holds();
        worst_mean = std::max(worst_mean, e->mean);
        worst_outline = std::max(worst_outline, e->silhouette_max.value_or(0.0));
    }
    if (views == 0) return;
    std::printf("ray-cast (no mesh) against the exact image, all views  %zu\n", views);
    std::printf("  outline within 1/2 px and mean <= 1/255  %s\n", percent(held, views).c_str());
    std::printf("  worst mean %.3f/255, worst outline %.3f px\n", worst_mean, worst_outline);
}

}  // namespace

void print_verify_table(const std::vector<Row>& rows, const std::string& offers, const VerifyOptions& options,
                        MatchLevel level) {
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
    std::printf("GL context: %s\n", offers.c_str());
    std::printf("seed %llu, %d views, sizes 64 to %d\n", static_cast<unsigned long long>(options.seed),
                options.count, options.max_side);
    std::printf("the match at the %s level%s\n", level_name(level).c_str(),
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
    print_ray_cast_summary(rows);
    std::printf("auto estimate at 1024x1024: median %.2f ms over the egg views\n", median_estimate_ms(rows));

    for (const Row& row : rows)
        if (row.result.egg && !row.result.target_predicted)
            std::printf("out of reach (predicted) case %d: %s; N = %d; outline %.3f px, mean %.3f/255\n",
                        row.index, describe_case(row.sweep_case).c_str(), row.result.n,
                        row.result.error.silhouette_max.value_or(0.0), row.result.error.mean);
}

}  // namespace phonglab::cli
