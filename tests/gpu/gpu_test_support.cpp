#include "gpu_test_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "catch_compat.h"
#include "phonglab/core/raster/sample_pattern.h"

namespace phonglab::test {
namespace {

// Why this build cannot run the [gpu] tests at all, or empty: a build with no headless context, or
// PHONGLAB_CONTEXT naming one it was configured without. A context that is built but cannot be
// created is a failure, not a skip.
std::string missing_context() {
    const char* value = std::getenv("PHONGLAB_CONTEXT");
    std::optional<HeadlessContext> context = value && *value ? parse_context(value) : default_context();
    if (value && *value && !context)
        return {};  // a bad value: the tests fail with context_from_environment's error
    if (!context)
        return "this build has no headless context (PHONGLAB_WITH_EGL and PHONGLAB_WITH_OSMESA are OFF)";
    if (!context_built(*context)) return "this build has no " + context_name(*context) + " context";
    return {};
}

// Exits 77, which ctest reports as skipped (SKIP_RETURN_CODE), before any [gpu] test runs.
struct SkipWithoutContext : Catch::EventListenerBase {
    using Catch::EventListenerBase::EventListenerBase;
    void testRunStarting(Catch::TestRunInfo const&) override {
        if (std::string reason = missing_context(); !reason.empty()) {
            std::cout << "skipped: " << reason << "\n";
            std::exit(77);
        }
    }
};
CATCH_REGISTER_LISTENER(SkipWithoutContext)

}  // namespace

HeadlessRenderer& headless() {
    static HeadlessRenderer renderer;  // one context per process: creating one costs more than a frame
    return renderer;
}

std::string rasterizer_caveat(const std::string& gl_renderer) {
    if (is_llvmpipe(gl_renderer)) return {};
    return "the GL renderer is \"" + gl_renderer + "\", not llvmpipe: checked at the conformant level, " +
           "where what GL leaves to the rasterizer is either outcome (docs/image-match.md)\n";
}

MatchLevel context_level() {
    static const MatchLevel level = level_for_renderer(headless().gl_renderer());
    return level;
}

SweepContext sweep_context() {
    SweepContext context;
    context.level = context_level();
    context.subpixel_bits = std::max(headless().subpixel_bits(), kLeastSubpixelBits);
    context.four_samples = needs_samples(4).empty();
    return context;
}

ReferenceRender context_reference(const Scene& scene, int width, int height) {
    if (context_level() == MatchLevel::exact) return render_reference(scene, width, height);
    return render_reference(scene, width, height, Conformance{sweep_context().subpixel_bits});
}
ReferenceRender context_reference(const Scene& scene, const Mesh& mesh, int width, int height) {
    if (context_level() == MatchLevel::exact) return render_reference(scene, mesh, width, height);
    std::optional<SamplePattern> pattern = reference_sample_pattern(scene.samples);
    return context_reference(scene, mesh, width, height, pattern->positions);
}
ReferenceRender context_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                  const std::vector<glm::dvec2>& sample_positions) {
    std::optional<Conformance> conformance;
    if (context_level() == MatchLevel::conformant) conformance = Conformance{sweep_context().subpixel_bits};
    return render_reference(scene, mesh, width, height, sample_positions, conformance);
}

std::string needs_llvmpipe(const std::string& what) {
    std::string renderer = headless().gl_renderer();
    if (is_llvmpipe(renderer)) return {};
    return what + " holds llvmpipe's own choices, and this context's renderer is \"" + renderer + "\"";
}

std::string needs_samples(int samples) {
    std::vector<int> offered = headless().offered_sample_counts();
    if (std::find(offered.begin(), offered.end(), samples) == offered.end())
        return std::to_string(samples) + " samples per pixel: this context (" + headless().gl_renderer() +
               ") does not offer them";
    if (std::string why = reference_positions_differ(headless().sample_positions(samples), samples); !why.empty())
        return std::to_string(samples) + " samples per pixel: " + why;
    return {};
}

std::string failures_dir() { return PHONGLAB_TEST_FAILURES_DIR; }

namespace {

// The report of a comparison made, and on failure both images and the heat map written.
MatchResult reported(const std::string& name, const Image& gpu, const Image& reference, Comparison comparison) {
    MatchResult result{std::move(comparison), ""};
    result.report = describe(result.comparison);
    if (!result.comparison.matches()) {
        std::filesystem::create_directories(failures_dir());
        std::string stem = failures_dir() + "/" + name;
        save_png(stem + "-gpu.png", gpu);
        save_png(stem + "-reference.png", reference);
        save_png(stem + "-heatmap.png", difference_heatmap(gpu, reference));
        result.report += "images: " + stem + "-{gpu,reference,heatmap}.png\n";
        result.report += rasterizer_caveat(headless().gl_renderer());
    }
    return result;
}

}  // namespace

MatchResult check_against(const std::string& name, const Image& gpu, const Image& reference) {
    return reported(name, gpu, reference, compare_images(gpu, reference));
}

// The conformant level's lines (reference.lines) judged as lines too.
MatchResult check_against(const std::string& name, const Image& gpu, const ReferenceRender& reference) {
    Image resolved = resolve_ties(gpu, reference.image, reference.alternatives).image;
    Comparison comparison = compare_images(gpu, resolved);
    add_line_check(comparison, gpu, reference.lines);
    return reported(name, gpu, resolved, std::move(comparison));
}

}  // namespace phonglab::test
