#include "phonglab/core/raster/sample_pattern.h"

#include <cmath>

namespace phonglab {

const std::vector<SamplePattern>& known_sample_patterns() {
    // Mesa 22.3.6's llvmpipe: GL_MAX_SAMPLES 4, and 4 the only count above 1 (asking for 2 or 3 gives
    // 4). The standard 4× pattern, a rotated grid on the 1/8-pixel grid.
    static const std::vector<SamplePattern> patterns = {
        {"llvmpipe", 4, {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}},
    };
    return patterns;
}

std::optional<SamplePattern> reference_sample_pattern(int samples) {
    if (samples == 1) return SamplePattern{"", 1, {{0.5, 0.5}}};
    for (const SamplePattern& pattern : known_sample_patterns())
        if (pattern.renderer == "llvmpipe" && pattern.samples == samples) return pattern;
    return std::nullopt;
}

std::vector<int> reference_sample_counts() {
    std::vector<int> counts;
    for (int samples = 1; samples <= 256; ++samples)
        if (reference_sample_pattern(samples)) counts.push_back(samples);
    return counts;
}

std::string reference_positions_differ(const std::vector<glm::vec2>& reported, int samples) {
    std::optional<SamplePattern> pattern = reference_sample_pattern(samples);
    if (!pattern) return "the reference has no sample positions for " + std::to_string(samples) + " samples";
    if (reported.size() != pattern->positions.size())
        return "the context reports " + std::to_string(reported.size()) + " sample positions for " +
               std::to_string(samples) + " samples";
    for (std::size_t i = 0; i < reported.size(); ++i)
        if (std::abs(reported[i].x - pattern->positions[i].x) > 1.0 / 512.0 ||
            std::abs(reported[i].y - pattern->positions[i].y) > 1.0 / 512.0)
            return "the context puts sample " + std::to_string(i) + " elsewhere than the reference's " +
                   pattern->renderer + " pattern";
    return {};
}

}  // namespace phonglab
