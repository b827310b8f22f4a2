#include "gpu_test_support.h"

#include <filesystem>

namespace phonglab::test {

HeadlessRenderer& headless() {
    static HeadlessRenderer renderer;  // one context per process: creating one costs more than a frame
    return renderer;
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
    }
    return result;
}

MatchResult check_against(const std::string& name, const Image& gpu, const ReferenceRender& reference) {
    return check_against(name, gpu, resolve_ties(gpu, reference.image, reference.alternative).image);
}

}  // namespace phonglab::test
