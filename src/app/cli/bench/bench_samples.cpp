#include "bench_samples.h"

#include "app/cli/bench/bench_study.h"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/image/render_error.h"
#include "printf_text.h"
#include "phonglab/app/cli/bench/timing.h"

namespace phonglab::bench {
namespace {

constexpr int kSize = 512;
// The error levels (1/255, against the area-sampled truth) the frontier tables answer for: of the mean,
// and of the p99, which the outline's staircase sets.
constexpr double kMeanLevels[] = {4.0, 2.0, 1.0, 0.5, 0.25};
constexpr double kP99Levels[] = {32.0, 16.0, 8.0, 4.0};

struct SampledRow {
    ShadingRate rate = ShadingRate::fragment;
    bool ray_cast = false;  // the object ray-cast, no mesh (one sample per pixel; n and rate unused)
    int n = 0;
    bool is_auto = false;
    int samples = 1;
    double gpu_ms = 0.0;
    RenderError area, point;  // against the area-sampled and the point-sampled truth
    bool pareto = false;      // no other setting is both faster and closer to the area-sampled truth
};

std::string setting_of(const SampledRow& r) {
    if (r.ray_cast) return "ray-cast (no mesh), 1 sample";
    return printf_text("N = %s%d, %s, %d sample%s", r.is_auto ? "auto " : "", r.n, shading_rate_phrase(r.rate),
                       r.samples, r.samples == 1 ? "" : "s");
}

// The object alone (overlays are no part of the exact image), at that rate, N and samples per pixel.
Scene object_scene(const Scene& base, ShadingRate rate, int n, int samples) {
    Scene scene = base;
    scene.overlays.normals = false;
    scene.overlays.light_markers = false;
    scene.lighting.shading = rate;
    scene.object.tessellation = n;
    scene.samples = samples;
    return scene;
}

// The median of enough frames to fill min_ms (at least `frames`), after two untimed ones.
double frame_ms(HeadlessRenderer& gpu, const Scene& scene, int size, int frames, double min_ms) {
    return frame_median_ms(2, frames, min_ms, [&] { gpu.draw(scene, size, size); });
}

// Two scenes' median frame times, their frames interleaved in turns (medians_in_turns).
std::pair<double, double> frame_ms_in_turns(HeadlessRenderer& gpu, const Scene& a, const Scene& b, int size,
                                            int turns) {
    auto frame_of = [&](const Scene& scene) {
        return [&gpu, &scene, size] { return time_ms([&] { gpu.draw(scene, size, size); }); };
    };
    std::vector<double> ms = medians_in_turns(turns, {frame_of(a), frame_of(b)});
    return {ms[0], ms[1]};
}

void mark_pareto(std::vector<SampledRow>& rows) {
    for (SampledRow& r : rows) {
        r.pareto = std::none_of(rows.begin(), rows.end(), [&](const SampledRow& o) {
            return &o != &r && o.gpu_ms <= r.gpu_ms && o.area.mean <= r.area.mean &&
                   (o.gpu_ms < r.gpu_ms || o.area.mean < r.area.mean);
        });
    }
}

std::string table_of(const std::vector<SampledRow>& rows) {
    std::string text = printf_text("%-36s %7s | %7s %4s %8s %8s | %7s %4s %7s\n", "", "gpu ms", "mean", "p99",
                                   "outline", "outl p99", "mean", "p99", "sil max");
    for (const SampledRow& r : rows)
        text += printf_text("%-36s %7.2f | %7.3f %4d %8.2f %8d | %7.3f %4d %7.3f%s\n", setting_of(r).c_str(),
                            r.gpu_ms, r.area.mean, r.area.p99, r.area.outline_mean, r.area.outline_p99,
                            r.point.mean, r.point.p99, r.point.silhouette_max.value_or(-1.0),
                            r.pareto ? "  frontier" : "");
    return text;
}

// For each level of the mean (or, with `p99`, of the p99), the fastest setting at or under it.
std::string frontier_of(const std::vector<SampledRow>& rows, bool p99) {
    std::string text =
        printf_text("%-12s %-36s %7s %7s %4s %8s %7s\n", p99 ? "p99 <=" : "mean <=", "cheapest setting",
                    "gpu ms", "mean", "p99", "outline", "sil max");
    std::vector<double> levels(std::begin(kMeanLevels), std::end(kMeanLevels));
    if (p99) levels.assign(std::begin(kP99Levels), std::end(kP99Levels));
    for (double level : levels) {
        std::string name = printf_text(p99 ? "%.0f/255" : "%.2f/255", level);
        const SampledRow* best = nullptr;
        for (const SampledRow& r : rows)
            if ((p99 ? r.area.p99 : r.area.mean) <= level && (!best || r.gpu_ms < best->gpu_ms)) best = &r;
        if (!best) {
            text += printf_text("%-12s none of the settings measured\n", name.c_str());
            continue;
        }
        text += printf_text("%-12s %-36s %7.2f %7.3f %4d %8.2f %7.3f\n", name.c_str(),
                            setting_of(*best).c_str(), best->gpu_ms, best->area.mean, best->area.p99,
                            best->area.outline_mean, best->point.silhouette_max.value_or(-1.0));
    }
    return text;
}

std::string csv_of(std::vector<SampledRow> rows) {
    std::sort(rows.begin(), rows.end(),
              [](const SampledRow& a, const SampledRow& b) { return a.gpu_ms < b.gpu_ms; });
    std::ostringstream out;
    out << "size,rate,n,auto,samples,gpu_ms,area_mean,area_p99,area_outline_mean,area_outline_p99,point_mean,"
           "point_p99,silhouette_max_px,frontier\n";
    for (const SampledRow& r : rows)
        out << kSize << ',' << (r.ray_cast ? "ray-cast" : shading_rate_name(r.rate)) << ',' << r.n << ',' << (r.is_auto ? 1 : 0) << ','
            << r.samples << ',' << r.gpu_ms << ',' << r.area.mean << ',' << r.area.p99 << ','
            << r.area.outline_mean << ',' << r.area.outline_p99 << ',' << r.point.mean << ',' << r.point.p99
            << ',' << r.point.silhouette_max.value_or(-1.0) << ',' << (r.pareto ? 1 : 0) << '\n';
    return out.str();
}

// How far K = 16 and 64 rays per pixel are from K = 256: what picks kAreaTruthSamples.
std::string convergence(const Scene& base, const std::function<void(const std::string&)>& progress) {
    progress("the area-sampled truth's convergence: K = 256 at 512x512");
    Scene scene = object_scene(base, ShadingRate::fragment, 0, 256);
    Image truth;
    double truth_ms = time_ms([&] { truth = render_exact(scene, kSize, kSize); });
    std::string text = printf_text(
        "\nthe area-sampled truth's convergence, %dx%d: K rays per pixel against K = 256 (%.1f s), in 1/255 "
        "(outline: pixels not fully covered or empty in both)\n%6s %9s %8s %4s %8s %8s\n",
        kSize, kSize, truth_ms / 1000.0, "K", "exact ms", "mean", "p99", "outline", "outl p99");
    for (int k : {1, 4, 16, 64}) {
        progress("the area-sampled truth's convergence: K = " + std::to_string(k));
        scene.samples = k;
        Image image;
        double ms = time_ms([&] { image = render_exact(scene, kSize, kSize); });
        RenderError e = render_error(image, truth, nullptr, 256);
        text += printf_text("%6d %9.0f %8.3f %4d %8.2f %8d\n", k, ms, e.mean, e.p99, e.outline_mean,
                            e.outline_p99);
    }
    return text;
}

}  // namespace

SamplesStudy study_samples(HeadlessRenderer& gpu, const Scene& base, const std::vector<int>& offered,
                           bool quick, const std::function<void(const std::string&)>& progress) {
    const std::vector<int> tessellations =
        quick ? std::vector<int>{16, 32, 64, 128} : std::vector<int>{8, 16, 32, 64, 128, 256};
    const int frames = quick ? 5 : 15;
    const double min_ms = quick ? 100.0 : 250.0;
    progress("samples: the point-sampled and the area-sampled truth");
    Scene truth_scene = object_scene(base, ShadingRate::fragment, 0, 1);
    Image point = render_exact(truth_scene, kSize, kSize);
    truth_scene.samples = kAreaTruthSamples;
    Image area;
    double area_ms = time_ms([&] { area = render_exact(truth_scene, kSize, kSize); });
    OutlineDistance distance = exact_outline_distance(truth_scene, kSize, kSize);

    std::vector<SampledRow> rows;
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex, ShadingRate::surface}) {
        std::vector<std::pair<int, bool>> ns;
        for (int n : tessellations) ns.push_back({n, false});
        ns.push_back(
            {resolved_object(object_scene(base, rate, kAutoTessellation, 1), kSize, kSize).tessellation,
             true});
        for (auto [n, is_auto] : ns)
            for (int samples : offered) {
                SampledRow row;
                row.rate = rate, row.n = n, row.is_auto = is_auto, row.samples = samples;
                progress("samples: " + setting_of(row));
                Scene scene = object_scene(base, rate, n, samples);
                Image image = gpu.render(scene, kSize, kSize);
                row.area = render_error(image, area, nullptr, kAreaTruthSamples);
                row.point = render_error(image, point, distance);
                row.gpu_ms = frame_ms(gpu, scene, kSize, frames, min_ms);
                rows.push_back(row);
            }
    }
    {  // the ray-cast at one sample: more would copy its one colour into each (render refuses them)
        SampledRow row;
        row.ray_cast = true;
        progress("samples: " + setting_of(row));
        Scene scene = object_scene(base, ShadingRate::fragment, 0, 1);
        gpu.renderer().set_object_drawing(gl::ObjectDrawing::ray_cast);
        Image image = gpu.render(scene, kSize, kSize);
        row.area = render_error(image, area, nullptr, kAreaTruthSamples);
        row.point = render_error(image, point, distance);
        row.gpu_ms = frame_ms(gpu, scene, kSize, frames, min_ms);
        gpu.renderer().set_object_drawing(gl::ObjectDrawing::mesh);
        rows.push_back(row);
    }
    mark_pareto(rows);

    SamplesStudy study;
    std::string offered_words;
    for (int s : offered) {
        if (!offered_words.empty()) offered_words += ", ";
        offered_words += std::to_string(s);
    }
    study.text += printf_text(
        "\nsamples per pixel (the GPU offers %s), the scene's object at %dx%d, %s model; errors in "
        "1/255 "
        "against the area-sampled truth (%d rays per pixel, %.1f s) and the point-sampled one\n",
        offered_words.c_str(), kSize, kSize,
        base.lighting.model.model == LightingModel::phong ? "phong" : "fixed-function", kAreaTruthSamples,
        area_ms / 1000.0);
    study.text +=
        printf_text("%-36s %7s | %-31s | %s\n", "", "", "area-sampled truth", "point-sampled truth");
    study.text += table_of(rows);
    study.text +=
        "\nthe frontier: for each mean error against the area-sampled truth, the cheapest setting that "
        "reaches it (sil max: the outline metric against the point-sampled truth)\n";
    study.text += frontier_of(rows, false);
    study.text += frontier_of(rows, true);
    if (std::find(offered.begin(), offered.end(), 4) != offered.end()) {
        study.text += "\nwhat 4 samples cost over 1 at the auto N, per fragment (frames timed in turns)\n";
        for (int size : {512, 1024}) {
            progress("samples: 4 against 1 at " + std::to_string(size));
            int n =
                resolved_object(object_scene(base, ShadingRate::fragment, kAutoTessellation, 1), size, size)
                    .tessellation;
            auto [one, four] =
                frame_ms_in_turns(gpu, object_scene(base, ShadingRate::fragment, n, 1),
                                  object_scene(base, ShadingRate::fragment, n, 4), size, quick ? 10 : 40);
            study.text += printf_text("  %dx%d, N = auto %d: 1 sample %.2f ms, 4 samples %.2f ms: %.2fx\n",
                                      size, size, n, one, four, four / one);
        }
    }
    if (!quick) study.text += convergence(base, progress);
    study.csv = csv_of(rows);
    return study;
}

}  // namespace phonglab::bench
