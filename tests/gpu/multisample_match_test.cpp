// The GPU at 4 samples per pixel against the CPU reference at 4: the example scenes and seeded random
// views must match (docs/image-match.md: coverage is "any sample covered", the edge band compares the
// covered fraction in alpha), and wrong images must not: the reference at 1 sample, or at 4 with
// one sample moved.
#include "catch_compat.h"

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/orbit.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab {
namespace {

constexpr int kSamples = 4;
constexpr int kSize = 320;

test::MatchResult match_at_four(const std::string& name, Scene scene, int width, int height) {
    scene.samples = kSamples;
    return test::check_against(name, test::headless().render(scene, width, height),
                               test::context_reference(scene, width, height));
}

// The camera anywhere around the object, close to far; overlays and shading rate by turns.
Scene random_view(std::mt19937& random, int view) {
    std::uniform_real_distribution<double> distance(7.0, 30.0), theta(-180.0, 180.0), phi(-85.0, 85.0);
    Scene scene = default_scene();
    scene.object.tessellation = 48;
    scene.overlays.normals = view % 2 == 0;
    scene.lighting.shading = view % 3 == 0 ? ShadingRate::vertex : ShadingRate::fragment;
    Orbit orbit{distance(random), theta(random), phi(random)};
    scene.camera.eye = scene.camera.target + orbit_offset(orbit);
    return scene;
}

}  // namespace

TEST_CASE("4 samples: the example scenes match the reference at 4 samples", "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PHONGLAB_SCENES_DIR)) {
        if (entry.path().extension() != ".json") continue;
        ++scenes;
        test::MatchResult result = match_at_four("4-samples-" + entry.path().stem().string(),
                                                 load_scene(entry.path().string()), kSize, kSize);
        INFO(entry.path().filename().string() << "\n" << result.report);
        CHECK(result.comparison.matches());
    }
    CHECK(scenes >= 5);
}

TEST_CASE("4 samples: seeded random views match the reference at 4 samples", "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));
    std::mt19937 random(415);
    for (int view = 0; view < 6; ++view) {
        Scene scene = random_view(random, view);
        test::MatchResult result = match_at_four("4-samples-view-" + std::to_string(view), scene, 256, 256);
        INFO("view " << view << " eye " << scene.camera.eye.x << " " << scene.camera.eye.y << " "
                     << scene.camera.eye.z << "\n"
                     << result.report);
        CHECK(result.comparison.matches());
    }
}

// Each wrong image must be reported as different: otherwise the checks above prove nothing.
TEST_CASE("4 samples: the image check fails for a wrong image", "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));
    Scene scene = default_scene();
    scene.samples = kSamples;
    const Image gpu = test::headless().render(scene, kSize, kSize);
    SECTION("the reference at 1 sample") {
        Scene one = scene;
        one.samples = 1;
        test::MatchResult result =
            test::check_against("4-samples-wrong-one-sample", gpu, test::context_reference(one, kSize, kSize));
        INFO(result.report);
        CHECK_FALSE(result.comparison.matches());
    }
    SECTION("one sample moved by 1/4 pixel") {
        std::vector<glm::dvec2> moved = reference_sample_pattern(kSamples)->positions;
        moved[0].x += 0.25;
        Mesh mesh = build_object_mesh(resolved_object(scene, kSize, kSize));
        test::MatchResult result = test::check_against("4-samples-wrong-sample-moved", gpu,
                                                       test::context_reference(scene, mesh, kSize, kSize, moved));
        INFO(result.report);
        CHECK_FALSE(result.comparison.matches());
    }
}

}  // namespace phonglab

namespace phonglab {

TEST_CASE("4 samples: triangle ties take the GPU's outcome there, and only there", "[gpu][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));
    // A swept view (near plane 0.016) where the GPU's float vertex stage snaps outline vertices
    // otherwise than the reference's doubles: four outline pixels one sample apart.
    Scene scene = load_scene(std::filesystem::path(PHONGLAB_REGRESSION_DIR) /
                             "4-samples-float-vertex-at-a-sample-451x451.json");
    REQUIRE(scene.samples == kSamples);
    constexpr int kSide = 451;
    // The N it was found at: auto's under the one-sample outline target (at 4 samples auto now
    // takes a finer mesh, whose vertices fall elsewhere).
    scene.object.tessellation = estimate_tessellation(scene, kSide, kSide, ErrorTarget{}).n;
    const Image gpu = test::headless().render(scene, kSide, kSide);
    const ReferenceRender reference = test::context_reference(scene, kSide, kSide);
    CHECK(reference.depth_ties() > 0);
    test::MatchResult with_ties = test::check_against("4-samples-triangle-ties", gpu, reference);
    INFO(with_ties.report);
    CHECK(with_ties.comparison.matches());
    Comparison without_ties = compare_images(gpu, reference.image);
    INFO(describe(without_ties));
    CHECK_FALSE(without_ties.matches());
    // Neither outcome at the ties: each channel 40/255 from the image's value, on the side away from
    // the other outcome's (or beyond it where that leaves [0, 255]). It fails.
    Image wrong = gpu;
    int ties = 0;
    for (std::size_t i = 0; i < wrong.rgba.size(); i += 4) {
        if (std::equal(reference.image.rgba.begin() + i, reference.image.rgba.begin() + i + 4,
                       reference.alternatives.front().rgba.begin() + i))
            continue;
        ++ties;
        for (std::size_t c = i; c < i + 4; ++c) {
            int own = reference.image.rgba[c], other = reference.alternatives.front().rgba[c];
            int away = other > own ? own - 40 : own + 40;
            if (away < 0 || away > 255) away = other > own ? other + 40 : other - 40;  // beyond the other
            wrong.rgba[c] = static_cast<std::uint8_t>(std::clamp(away, 0, 255));
        }
    }
    CAPTURE(ties);
    test::MatchResult wrong_result = test::check_against("4-samples-triangle-ties-wrong", wrong, reference);
    INFO(wrong_result.report);
    CHECK_FALSE(wrong_result.comparison.matches());
}

}  // namespace phonglab
