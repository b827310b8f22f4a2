#include "gpu_test_support.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "catch_compat.h"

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
    if (gl_renderer.find("llvmpipe") != std::string::npos) return {};
    return "the GL renderer is \"" + gl_renderer +
           "\", not llvmpipe: the reference follows llvmpipe's rules (vertices snapped to 1/256 pixel, its "
           "top-left fill rule, its depth interpolation), and this rasterizer may differ in its subpixel "
           "precision, fill rule or depth precision (docs/headless.md)\n";
}

std::string failures_dir() { return PHONGLAB_TEST_FAILURES_DIR; }

MatchResult check_against(const std::string& name, const Image& gpu, const Image& reference) {
    MatchResult result{compare_images(gpu, reference), ""};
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

MatchResult check_against(const std::string& name, const Image& gpu, const ReferenceRender& reference) {
    return check_against(name, gpu, resolve_ties(gpu, reference.image, reference.alternative).image);
}

}  // namespace phonglab::test
