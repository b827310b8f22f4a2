// The reference's table of sample positions (sample_pattern.h) against the context it was read from:
// every count the context offers has its pattern in the table, at the positions the context reports.
#include "catch_compat.h"

#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/raster/sample_pattern.h"

namespace phonglab {

TEST_CASE("sample patterns: the reference's table holds what the context reports", "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::headless().offered_sample_counts().back() > 1
                         ? std::string()
                         : "this context (" + test::headless().gl_renderer() + ") offers 1 sample per pixel only");
    const std::string renderer = test::headless().gl_renderer();
    const std::string name = renderer.substr(0, renderer.find(' '));
    CAPTURE(renderer);
    int checked = 0;
    for (int samples : test::headless().offered_sample_counts()) {
        if (samples == 1) continue;
        std::vector<glm::vec2> reported = test::headless().sample_positions(samples);
        const SamplePattern* stored = nullptr;
        for (const SamplePattern& pattern : known_sample_patterns())
            if (pattern.renderer == name && pattern.samples == samples) stored = &pattern;
        CAPTURE(samples, reported);
        if (!stored) {
            // Another renderer's counts are not in the table; llvmpipe's, which the reference follows, must
            // be.
            CHECK(name != "llvmpipe");
            continue;
        }
        REQUIRE(stored->positions.size() == reported.size());
        for (std::size_t i = 0; i < reported.size(); ++i) {
            CHECK(stored->positions[i].x == Approx(reported[i].x).margin(1e-6));
            CHECK(stored->positions[i].y == Approx(reported[i].y).margin(1e-6));
        }
        ++checked;
    }
    if (name == "llvmpipe") CHECK(checked >= 1);
}

}  // namespace phonglab
