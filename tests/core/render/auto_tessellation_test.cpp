// "tessellation": "auto": the scene file's form, the two predictions against independent
// computations, and the resolved N meeting its target on the default scene, a close-up and a
// far-away camera (the CPU reference's image against the exact one).
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene_json.h"
#include "test_files.h"

using namespace phonglab;
using phonglab::test::error_of;

namespace {

Scene plain_scene(double eye_z = 20.0, ShadingRate rate = ShadingRate::fragment) {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.camera.eye = {0.0, 0.0, eye_z};
    scene.lighting.shading = rate;
    return scene;
}

// The largest distance between the profile curve and its chords for rows u = i/n, found by sampling
// each chord densely — no second fundamental form, no series.
double profile_sagitta(int n) {
    double largest = 0.0;
    for (int i = 0; 2 * i < n; ++i) {
        EggProfile a = egg_profile(static_cast<double>(i) / n),
                   b = egg_profile(static_cast<double>(i + 1) / n);
        double dx = b.f - a.f, dy = b.g - a.g, length = std::hypot(dx, dy);
        for (int k = 1; k < 200; ++k) {
            EggProfile p = egg_profile((i + k / 200.0) / n);
            largest = std::max(largest, std::abs((p.f - a.f) * dy - (p.g - a.g) * dx) / length);
        }
    }
    return largest;
}

}  // namespace

TEST_CASE("tessellation auto in the scene file: read, written back, the default scene's setting", "[auto]") {
    Scene scene = parse_scene(R"({"object": {"tessellation": "auto"}})", "scene.json");
    CHECK(scene.object.tessellation == kAutoTessellation);
    CHECK(default_scene().object.tessellation == kAutoTessellation);
    CHECK(scene_to_json(default_scene()).find("\"tessellation\": \"auto\"") != std::string::npos);
    CHECK(parse_scene(scene_to_json(scene), "again") == scene);
    Scene fixed = parse_scene(R"({"object": {"tessellation": 96}})", "scene.json");
    CHECK(fixed.object.tessellation == 96);
    CHECK(scene_to_json(fixed).find("\"tessellation\": 96") != std::string::npos);
    CHECK(parse_scene(scene_to_json(fixed), "again") == fixed);
    // 0 is how the Scene spells "auto", never how a file does; other strings are refused.
    CHECK(error_of(R"({"object": {"tessellation": 0}})") ==
          "scene.json: /object/tessellation: 0 is outside [2, 2048] (the memory cap: the mesh is about 200 "
          "MB at 2048)");
    CHECK(error_of(R"({"object": {"tessellation": "Auto"}})") ==
          "scene.json: /object/tessellation: \"Auto\" is not an integer or \"auto\"");
    CHECK(error_of(R"({"object": {"tessellation": null}})") ==
          "scene.json: /object/tessellation: null is not an integer or \"auto\"");
}

TEST_CASE("a mesh needs a resolved N, and the sphere and a fixed N pass through as they are", "[auto]") {
    Scene scene = plain_scene();
    CHECK_THROWS_AS(build_object_mesh(scene.object), std::invalid_argument);
    ObjectSettings resolved = resolved_object(scene, 256, 256);
    CHECK(resolved.tessellation >= kMinTessellation);
    CHECK(resolved.tessellation % 2 == 0);
    CHECK(build_egg_mesh(resolved.tessellation, NormalMode::fixed).vertices.size() ==
          build_object_mesh(resolved).vertices.size());
    scene.object.tessellation = 40;
    CHECK(resolved_object(scene, 256, 256) == scene.object);
    scene.object.tessellation = kAutoTessellation;
    scene.object.shape = Shape::sphere;
    CHECK(resolved_object(scene, 256, 256) == scene.object);
}

TEST_CASE("the silhouette prediction is the chords' sagitta in pixels at the silhouette", "[auto]") {
    // A far camera with a narrow lens sees the egg nearly orthographically, its outline the profile
    // itself at the egg's distance: the prediction must agree with the chords measured directly (plus
    // the circle's sagitta, zero on the profile's outline rows near the poles and ≤ r·(π/2n)²/2 elsewhere).
    Scene scene = plain_scene(1000.0);
    scene.camera.fovy_deg = 1.0;
    scene.camera.far = 2000.0;
    const int size = 800;
    double pixels_per_unit = size / 2.0 / (1000.0 * std::tan(0.5 * 1.0 * std::acos(-1.0) / 180.0));
    for (int n : {16, 32, 64}) {
        double measured = profile_sagitta(n) * pixels_per_unit;
        double circle = kEggBoundingRadius * std::pow(std::acos(-1.0) / (2.0 * n), 2) / 2.0 * pixels_per_unit;
        double predicted = predicted_silhouette_deviation(scene, n, size, size);
        CAPTURE(n, measured, circle, predicted);
        CHECK(predicted >= 0.9 * measured);  // second order in 1/n: within 10 % once n ≥ 16
        CHECK(predicted <= 1.1 * measured + circle);
    }
    // ∝ 1/N² and ∝ the pixels per unit.
    CHECK(predicted_silhouette_deviation(scene, 64, size, size) ==
          Approx(predicted_silhouette_deviation(scene, 32, size, size) / 4.0).epsilon(1e-12));
    CHECK(predicted_silhouette_deviation(scene, 64, 2 * size, 2 * size) ==
          Approx(2.0 * predicted_silhouette_deviation(scene, 64, size, size)).epsilon(1e-12));
}

TEST_CASE("the shading prediction falls as 1/N^2, and Gouraud's is the larger", "[auto]") {
    for (int n : {32, 64}) {
        double fragment = predicted_shading_error(plain_scene(20.0, ShadingRate::fragment), n, 512, 512);
        double vertex = predicted_shading_error(plain_scene(20.0, ShadingRate::vertex), n, 512, 512);
        double fragment_finer =
            predicted_shading_error(plain_scene(20.0, ShadingRate::fragment), 2 * n, 512, 512);
        double vertex_finer =
            predicted_shading_error(plain_scene(20.0, ShadingRate::vertex), 2 * n, 512, 512);
        CAPTURE(n, fragment, vertex, fragment_finer, vertex_finer);
        CHECK(fragment_finer == Approx(fragment / 4.0).epsilon(0.25));  // second order, sampled: within 25 %
        CHECK(vertex_finer == Approx(vertex / 4.0).epsilon(0.25));
        CHECK(vertex >
              2.0 * fragment);  // the colour's curvature is the highlight's, the normal's is the egg's
    }
    // No light, nothing to shade wrongly (the phong model has no global ambient).
    Scene dark = plain_scene();
    dark.lights.clear();
    CHECK(predicted_shading_error(dark, 16, 512, 512) == 0.0);
}

TEST_CASE("the estimate is the smallest even N each prediction allows", "[auto]") {
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex}) {
        Scene scene = plain_scene(20.0, rate);
        TessellationEstimate e = estimate_tessellation(scene, 512, 512);
        ErrorTarget target;
        CAPTURE(rate == ShadingRate::vertex, e.silhouette_n, e.shading_n, e.n);
        CHECK(e.n == std::max(e.silhouette_n, e.shading_n));
        CHECK(e.silhouette_n % 2 == 0);
        CHECK(e.shading_n % 2 == 0);
        CHECK(predicted_silhouette_deviation(scene, e.silhouette_n, 512, 512) <=
              target.max_silhouette_deviation);
        CHECK(predicted_silhouette_deviation(scene, e.silhouette_n - 2, 512, 512) >
              target.max_silhouette_deviation);
        CHECK(predicted_shading_error(scene, e.shading_n, 512, 512) <= 0.9 * target.max_mean);
        CHECK(e.shading_n >= e.silhouette_n);  // the shading is tried from the silhouette's N upwards
        if (e.shading_n > e.silhouette_n) {  // found to within 6 %: an N that much below it fails
            int below = e.shading_n - std::max(2, e.shading_n / 16) - 2;
            below -= below % 2;
            CHECK(predicted_shading_error(scene, below, 512, 512) > 0.9 * target.max_mean);
        }
        CHECK(e.target_met);
    }
}

// The views a user reaches by scrolling in: the eye 0.25 from the surface (near 0.01), where the
// image is all surface and no silhouette is seen. N = 2 (an empty mesh) was picked there once.
TEST_CASE("auto: a close-up whose image is all surface gets a mesh that meets the target", "[auto]") {
    for (double z : {3.75, 4.0}) {
        Scene scene = default_scene();
        scene.overlays.light_markers = false;
        scene.camera.eye = {0.0, 0.0, z};
        scene.camera.near = 0.01;
        TessellationEstimate e = estimate_tessellation(scene, 160, 160);
        CAPTURE(z, e.silhouette_n, e.shading_n, e.n);
        CHECK(e.n >= kMinAutoTessellation);
        Scene fixed = scene;
        fixed.object.tessellation = e.n;
        Image mesh = render_reference(fixed, build_object_mesh(fixed.object), 160, 160).image;
        RenderError error =
            render_error(mesh, render_exact(scene, 160, 160), exact_outline_distance(scene, 160, 160));
        CAPTURE(error.coverage_mismatch, error.mean);
        CHECK(error.coverage_mismatch == 0);
        CHECK(meets(error));
        // and it can fail: the old answer, N = 2, covers nothing
        CHECK(
            render_reference(scene, build_egg_mesh(2, NormalMode::fixed), 160, 160).image.pixel(80, 80)[3] ==
            0);
    }
}

TEST_CASE("auto N meets its target: the default scene, a close-up and a far-away camera", "[auto]") {
    const int size = 256;
    struct Case {
        const char* name;
        double eye_z;
    };
    int n_of[3][2] = {};
    const Case cases[] = {{"default", 20.0}, {"close-up", 8.0}, {"far away", 80.0}};
    for (int c = 0; c < 3; ++c) {
        for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex}) {
            Scene scene = plain_scene(cases[c].eye_z, rate);
            int n = resolved_object(scene, size, size).tessellation;
            n_of[c][rate == ShadingRate::vertex] = n;
            RenderError error =
                render_error(render_reference(scene, size, size).image, render_exact(scene, size, size),
                             exact_outline_distance(scene, size, size));
            CAPTURE(cases[c].name, rate == ShadingRate::vertex, n, error.silhouette_max.value_or(-1.0),
                    error.mean);
            CHECK(meets(error));
        }
    }
    // Nearer means larger on screen means finer; Gouraud needs at least what Phong shading does. The
    // far-away egg spans fewer than 32 pixels: it takes the small-object floor.
    for (int rate = 0; rate < 2; ++rate) {
        CHECK(n_of[1][rate] > n_of[0][rate]);
        CHECK(n_of[2][rate] == kSmallObjectTessellation);
    }
    for (int c = 0; c < 3; ++c) CHECK(n_of[c][1] >= n_of[c][0]);
    // And a larger output needs at least as fine a mesh.
    Scene scene = plain_scene();
    CHECK(resolved_object(scene, 1024, 1024).tessellation > resolved_object(scene, 256, 256).tessellation);
}

TEST_CASE("TessellationResolver gives resolved_object's answer and re-estimates only on a change", "[auto]") {
    TessellationResolver resolver;
    Scene scene = plain_scene();
    CHECK(resolver.resolve(scene, 300, 300) == resolved_object(scene, 300, 300));
    scene.overlays.normals = true;  // not read by the estimate
    CHECK(resolver.resolve(scene, 300, 300) == resolved_object(scene, 300, 300));
    CHECK(resolver.resolve(scene, 900, 900) == resolved_object(scene, 900, 900));
    scene.camera.eye.z = 9.0;
    CHECK(resolver.resolve(scene, 900, 900) == resolved_object(scene, 900, 900));
    scene.lighting.shading = ShadingRate::vertex;
    CHECK(resolver.resolve(scene, 900, 900) == resolved_object(scene, 900, 900));
}

// A tiny egg seen from 40 above at fovy 100 (21 pixels of 325 × 73), per vertex with two lights and
// shininess 1: the shading prediction, over those few pixel centres, was content with N = 8, whose
// image is off by 40/255 at one pixel. The small-object floor takes N = 64.
TEST_CASE("auto: a tiny egg takes the small-object floor and its worst pixel comes close", "[auto]") {
    Scene scene = load_scene(std::string(PHONGLAB_REGRESSION_DIR) +
                             "/tiny-egg-per-vertex-highlight-from-above-325x73.json");
    const int width = 325, height = 73;
    TessellationEstimate e = estimate_tessellation(scene, width, height);
    CAPTURE(e.silhouette_n, e.shading_n, e.n);
    CHECK(e.shading_n < kSmallObjectTessellation);  // what the prediction alone would take
    CHECK(e.n >= kSmallObjectTessellation);
    Image exact = render_exact(scene, width, height);
    auto largest_error = [&](int n) {
        Scene fixed = scene;
        fixed.object.tessellation = n;
        Image mesh = render_reference(fixed, build_object_mesh(fixed.object), width, height).image;
        return render_error(mesh, exact).max;
    };
    CHECK(largest_error(e.n) <= 8);
    CHECK(largest_error(e.shading_n) > 8);  // the check tells the prediction's N apart
}

TEST_CASE("auto: the outline target tightens with the samples per pixel", "[auto]") {
    CHECK(outline_target(1) == 0.5);
    CHECK(outline_target(4) == 1.0 / 16.0);
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    int one = estimate_tessellation(scene, 256, 256).silhouette_n;
    scene.samples = 4;
    TessellationEstimate four = estimate_tessellation(scene, 256, 256);
    CAPTURE(one, four.silhouette_n);
    // The sagitta falls as 1/N²: an eighth of the deviation takes √8 times N.
    CHECK(four.silhouette_n == Approx(one * std::sqrt(8.0)).epsilon(0.1));
    CHECK(predicted_silhouette_deviation(scene, four.silhouette_n, 256, 256) <= outline_target(4));
}
