// The GPU against the reference over the corners of the scene space where float and double are
// likeliest to part (attenuation, shininess at its ends, lights close and far, near and far
// planes), each image checked for something drawn and, the object alone, for its coverage against
// the exact renderer; and the wrong images each check must refuse.
#include "catch_compat.h"

#include <functional>
#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

constexpr int kSize = 256;

struct Corner {
    std::string name;
    std::function<void(Scene&)> change;
};

std::vector<Corner> corners() {
    return {
        {"strong attenuation",
         [](Scene& s) {
             for (auto& l : s.lights) l.attenuation = {1.0, 0.5, 0.1};
         }},
        {"quadratic attenuation only",
         [](Scene& s) {
             for (auto& l : s.lights) l.attenuation = {0.0, 0.0, 0.01};
         }},
        {"attenuation by the viewer's distance",
         [](Scene& s) { s.lighting.model.attenuation_distance = AttenuationDistance::viewer; }},
        {"viewer attenuation, fixed-function, vertex",
         [](Scene& s) {
             s.lighting.model.attenuation_distance = AttenuationDistance::viewer;
             s.lighting.model.model = LightingModel::fixed_function;
             s.lighting.shading = ShadingRate::vertex;
         }},
        {"shininess 0", [](Scene& s) { s.material.shininess = 0.0; }},
        {"shininess 10000", [](Scene& s) { s.material.shininess = 10000.0; }},
        {"shininess 128, fixed-function",
         [](Scene& s) {
             s.material.shininess = 128.0;
             s.lighting.model.model = LightingModel::fixed_function;
         }},
        {"lights close to the surface",
         [](Scene& s) {
             for (auto& l : s.lights) l.orbit.radius = 5.2;
         }},
        {"lights far, unattenuated",
         [](Scene& s) {
             for (auto& l : s.lights) {
                 l.orbit.radius = 1e4;
                 l.attenuation = {1.0, 0.0, 0.0};
             }
         }},
        {"the lowest near plane accepted", [](Scene& s) { s.camera.near = 0.000382; }},
        {"a near plane through the egg", [](Scene& s) { s.camera.near = 17.0; }},
        {"a far plane through the egg", [](Scene& s) { s.camera.far = 19.0; }},
        {"a far plane at 1e6",
         [](Scene& s) {
             s.camera.far = 1e6;
             s.camera.near = 1.0;
         }},
    };
}

Scene base_scene() {
    Scene scene = default_scene();
    scene.object.tessellation = 64;
    return scene;
}

}  // namespace

TEST_CASE("scene space: GPU matches the reference at its corners, and draws what the exact renderer draws",
          "[gpu][scene-space]") {
    for (const Corner& corner : corners()) {
        for (bool overlays : {false, true}) {
            Scene scene = base_scene();
            corner.change(scene);
            scene.overlays.normals = overlays;
            scene.overlays.light_markers = overlays;
            INFO(corner.name << (overlays ? " with overlays" : ", the object alone"));
            ReferenceRender reference = test::context_reference(scene, kSize, kSize);
            Image gpu = test::headless().render(scene, kSize, kSize);
            test::MatchResult result = test::check_against("space-" + corner.name, gpu, reference);
            INFO(result.report);
            CHECK(result.comparison.matches());
            CHECK(result.comparison.covered_a > 1000);  // something was drawn, not just "no difference"
            if (overlays) continue;
            // The object alone: the mesh's coverage against the analytic surface's.
            Comparison against_exact = compare_images(gpu, render_exact(scene, kSize, kSize));
            INFO("against the exact renderer:\n" << describe(against_exact));
            CHECK(against_exact.coverage_ok);
            CHECK(against_exact.covered_b > 1000);
        }
    }
}

TEST_CASE("scene space: the checks refuse a wrong image", "[gpu][scene-space]") {
    Scene scene = base_scene();
    scene.overlays.normals = true;
    ReferenceRender reference = test::context_reference(scene, kSize, kSize);
    Image gpu = test::headless().render(scene, kSize, kSize);
    REQUIRE(test::check_against("wrong-base", gpu, reference).comparison.matches());

    SECTION("a stale ties file: the reference's ties from before the scene changed") {
        Scene before = scene;
        before.material.shininess = 24.0;
        ReferenceRender old = test::context_reference(before, kSize, kSize);
        TiesFile stale = decode_ties_png(encode_ties_png(old.image, old.alternatives.front()), "stale.ties.png");
        stale.layers = {old.alternatives.front()};
        CHECK_FALSE(ties_belong_to(stale, reference.image));
        TiesFile own =
            decode_ties_png(encode_ties_png(reference.image, reference.alternatives.front()), "own.ties.png");
        own.layers = {reference.alternatives.front()};
        CHECK(ties_belong_to(own, reference.image));
    }
    SECTION("a foreign ties file: one written for another image, or an image that is no ties file") {
        CHECK_THROWS_AS(decode_ties_png(encode_png(gpu), "gpu.png"), TiesError);  // no record
        Image another = reference.image;
        another.pixel(kSize / 2, kSize / 2)[0] ^= 1;  // one bit of one pixel: another image
        TiesFile foreign =
            decode_ties_png(encode_ties_png(another, reference.alternatives.front()), "another.ties.png");
        foreign.layers = {reference.alternatives.front()};
        CHECK_FALSE(ties_belong_to(foreign, reference.image));
    }
    SECTION("one normal line moved a pixel (two at the conformant level)") {
        Scene sparse = scene;  // few vertices: the normal lines stand apart
        sparse.object.tessellation = 8;
        Scene plain = sparse;
        plain.overlays.normals = false;
        ReferenceRender sparse_reference = test::context_reference(sparse, kSize, kSize);
        Image sparse_gpu = test::headless().render(sparse, kSize, kSize);
        REQUIRE(test::check_against("wrong-sparse-base", sparse_gpu, sparse_reference).comparison.matches());
        Image surface = test::headless().render(plain, kSize, kSize), moved = sparse_gpu;
        auto is_line = [&](int x, int y) {
            const std::uint8_t* p = sparse_gpu.pixel(x, y);
            return p[0] == 51 && p[1] == 255 && p[2] == 102;  // kNormalLineColour in 8 bits
        };
        // The longest 8-connected run of line pixels: one normal line seen from the side.
        std::vector<std::pair<int, int>> line;
        std::vector<bool> seen(kSize * kSize);
        for (int y0 = 1; y0 < kSize - 1; ++y0)
            for (int x0 = 1; x0 < kSize - 2; ++x0) {
                std::vector<std::pair<int, int>> run, todo{{x0, y0}};
                while (!todo.empty()) {
                    auto [x, y] = todo.back();
                    todo.pop_back();
                    if (x < 1 || y < 1 || x >= kSize - 2 || y >= kSize - 1 || seen[y * kSize + x] ||
                        !is_line(x, y))
                        continue;
                    seen[y * kSize + x] = true;
                    run.push_back({x, y});
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) todo.push_back({x + dx, y + dy});
                }
                if (run.size() > line.size()) line = run;
            }
        CAPTURE(line.size());
        REQUIRE(line.size() >= 3);
        for (auto [x, y] : line) std::copy_n(surface.pixel(x, y), 4, moved.pixel(x, y));
        // At the conformant level a line may lie a pixel off (GL's latitude for lines): two, diagonally.
        const int shift = test::context_level() == MatchLevel::exact ? 1 : 2;
        for (auto [x, y] : line)
            if (x + shift < kSize && y + shift * (shift - 1) / 2 < kSize)
                std::copy_n(sparse_gpu.pixel(x, y), 4, moved.pixel(x + shift, y + shift * (shift - 1) / 2));
        CHECK_FALSE(test::check_against("wrong-line-moved", moved, sparse_reference).comparison.matches());
    }
    SECTION("an empty image") {
        Image empty = gpu;
        for (std::size_t i = 0; i < empty.rgba.size(); i += 4)
            std::copy_n(gpu.pixel(0, 0), 4, &empty.rgba[i]);
        CHECK_FALSE(test::check_against("wrong-empty", empty, reference).comparison.matches());
        // Both empty (the camera turned away): no match either, and the exact image says so too.
        Scene away = scene;
        away.camera.target = {0.0, 0.0, 40.0};
        Image gpu_away = test::headless().render(away, kSize, kSize);
        Comparison both = compare_images(gpu_away, test::context_reference(away, kSize, kSize).image);
        CHECK(both.both_empty());
        CHECK_FALSE(both.matches());
        CHECK(compare_images(gpu_away, render_exact(away, kSize, kSize)).both_empty());
    }
}

}  // namespace phonglab
