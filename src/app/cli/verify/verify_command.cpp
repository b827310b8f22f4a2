// verify's work: the seeded sweep run case by case, its table (verify_report.h), and each failing case
// written as a scene file.
#include "app/cli/verify/verify_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/cli/verify/verify_report.h"
#include "phonglab/core/exit_status.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/render/sample_counts.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/sweep/verification_sweep.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::cli {
namespace {

// The level from the renderer (llvmpipe: exact, else conformant) unless --level forced one, with
// the context's subpixel bits and whether it offers 4 samples per pixel.
SweepContext sweep_context(const HeadlessRenderer& renderer, const std::optional<MatchLevel>& forced) {
    SweepContext context;
    context.level = forced ? *forced : level_for_renderer(renderer.gl_renderer());
    context.subpixel_bits = std::max(renderer.subpixel_bits(), kLeastSubpixelBits);
    context.four_samples = offers_samples(renderer.offered_sample_counts(), 4) &&
                           reference_positions_differ(renderer.sample_positions(4), 4).empty();
    return context;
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
    context.ray_cast = [&](const Scene& scene, int w, int h) {
        renderer.renderer().set_object_drawing(gl::ObjectDrawing::ray_cast);
        Image image = renderer.render(scene, w, h);
        renderer.renderer().set_object_drawing(gl::ObjectDrawing::mesh);
        return image;
    };
    std::vector<Row> rows;
    for (int k = 0; k < options.count; ++k) {
        SweepCase c = sweep_case(options.seed, k, options.max_side);
        std::cerr << "case " << k << ": " << describe_case(c) << "\n";
        rows.push_back({k, c, check_case(c, gpu, context)});
    }
    print_verify_table(rows, renderer.offers(), options, context.level);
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
        if (r.ray_cast_error)
            std::printf("; ray-cast outline %.3f px, mean %.3f/255%s", r.ray_cast_error->silhouette_max.value_or(0.0),
                        r.ray_cast_error->mean, r.ray_cast_holds() ? "" : " (MISSES the target)");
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

}  // namespace phonglab::cli
