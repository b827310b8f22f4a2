// The conformant level of the match (docs/image-match.md) on whatever context runs the tests: the
// GPU's images must conform (on llvmpipe too: what llvmpipe draws is one conformant outcome), and
// wrong images must still fail: a colour a few 1/255 off, a light turned, the normal lines moved two
// pixels, a triangle missing, a sample moved.
#include "catch_compat.h"

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab {
namespace {

constexpr int kSize = 256;

Conformance context_conformance() {
    return Conformance{test::sweep_context().subpixel_bits};
}

ReferenceRender conformant_reference(const Scene& scene, const Mesh& mesh,
                                     std::vector<glm::dvec2> positions = {}) {
    if (positions.empty()) positions = reference_sample_pattern(scene.samples)->positions;
    return render_reference(scene, mesh, kSize, kSize, positions, context_conformance());
}

ReferenceRender conformant_reference(const Scene& scene) {
    return conformant_reference(scene, build_object_mesh(resolved_object(scene, kSize, kSize)));
}

bool conforms(const std::string& name, const Image& gpu, const ReferenceRender& reference) {
    test::MatchResult result = test::check_against(name, gpu, reference);
    INFO(result.report);
    if (!result.comparison.matches()) std::cout << name << ": differ\n" << result.report;  // the figures, for the log
    return result.comparison.matches();
}

// The share of pixels where the conformant reference leaves the outcome free.
double free_share(const ReferenceRender& reference) {
    return static_cast<double>(reference.free_pixels()) / (static_cast<double>(kSize) * kSize);
}

}  // namespace

TEST_CASE("conformant level: the example scenes conform on this context", "[gpu][conformant]") {
    for (const char* name : {"default-lab5", "four-lights", "normals-shown", "raw-normals", "lab-sample-sphere"}) {
        Scene scene = load_scene(std::string(PHONGLAB_SCENES_DIR) + "/" + name + ".json");
        ReferenceRender reference = conformant_reference(scene);
        CAPTURE(name, free_share(reference));
        CHECK(free_share(reference) < 0.08);  // the edges and lines, not the surface: 5.3 % with normals at 256²
        CHECK(conforms(std::string("conformant-") + name, test::headless().render(scene, kSize, kSize), reference));
    }
}

TEST_CASE("conformant level: wrong images still fail", "[gpu][conformant]") {
    Scene scene = default_scene();
    const ReferenceRender reference = conformant_reference(scene);
    const Image gpu = test::headless().render(scene, kSize, kSize);
    REQUIRE(conforms("conformant-wrong-base", gpu, reference));
    SECTION("every covered pixel 3/255 brighter") {
        Image brighter = gpu;
        for (std::size_t i = 0; i < brighter.rgba.size(); i += 4)
            if (brighter.rgba[i + 3] > 0)
                for (int c = 0; c < 3; ++c) brighter.rgba[i + c] = static_cast<std::uint8_t>(std::min(255, brighter.rgba[i + c] + 3));
        CHECK_FALSE(conforms("conformant-wrong-brighter", brighter, reference));
    }
    SECTION("a light turned 3 degrees") {
        Scene turned = scene;
        turned.lights[0].orbit.theta_deg += 3.0;
        CHECK_FALSE(conforms("conformant-wrong-light", test::headless().render(turned, kSize, kSize), reference));
    }
    SECTION("one triangle missing") {
        Scene coarse = scene;
        coarse.object.tessellation = 8;
        Mesh mesh = build_object_mesh(resolved_object(coarse, kSize, kSize));
        const Image coarse_gpu = test::headless().render(coarse, kSize, kSize);
        REQUIRE(conforms("conformant-wrong-coarse", coarse_gpu, conformant_reference(coarse, mesh)));
        // The triangle whose first vertex faces the camera most squarely: large, and in full view.
        std::size_t facing = 0;
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
            if (mesh.vertices[mesh.indices[i]].normal.z > mesh.vertices[mesh.indices[facing]].normal.z) facing = i;
        mesh.indices.erase(mesh.indices.begin() + static_cast<std::ptrdiff_t>(facing),
                           mesh.indices.begin() + static_cast<std::ptrdiff_t>(facing) + 3);
        CHECK_FALSE(conforms("conformant-wrong-triangle", coarse_gpu, conformant_reference(coarse, mesh)));
    }
    SECTION("the normal lines moved two pixels") {
        Scene lines = scene;
        lines.overlays.normals = true;
        Scene plain = lines;
        plain.overlays.normals = false;
        const Image with = test::headless().render(lines, kSize, kSize), without = test::headless().render(plain, kSize, kSize);
        REQUIRE(conforms("conformant-wrong-lines-base", with, conformant_reference(lines)));
        Image moved = without;
        for (int y = 0; y + 2 < kSize; ++y)
            for (int x = 0; x + 2 < kSize; ++x)
                if (with.pixel(x, y)[0] != without.pixel(x, y)[0] || with.pixel(x, y)[1] != without.pixel(x, y)[1])
                    std::copy_n(with.pixel(x, y), 4, moved.pixel(x + 2, y + 2));
        CHECK_FALSE(conforms("conformant-wrong-lines-moved", moved, conformant_reference(lines)));
    }
}

TEST_CASE("conformant level: at 4 samples a sample moved by 1/4 pixel fails", "[gpu][conformant][multisample]") {
    PHONGLAB_SKIP_IF(test::needs_samples(4));
    Scene scene = default_scene();
    scene.samples = 4;
    const Image gpu = test::headless().render(scene, kSize, kSize);
    Mesh mesh = build_object_mesh(resolved_object(scene, kSize, kSize));
    REQUIRE(conforms("conformant-4-samples", gpu, conformant_reference(scene, mesh)));
    std::vector<glm::dvec2> moved = reference_sample_pattern(4)->positions;
    moved[0].x += 0.25;
    CHECK_FALSE(conforms("conformant-4-samples-moved", gpu, conformant_reference(scene, mesh, moved)));
}

}  // namespace phonglab
