// The area-sampled truth: render_exact with K rays per pixel. One ray is the point-sampled image, ray
// for ray; K rays give alpha in steps of 1/K and colour the mean of the rays' colours and the
// background's; the average converges as K grows; and only squares are taken.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>

#include "phonglab/core/render/sample_counts.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/lighting.h"
#include "phonglab/core/image/render_error.h"

using namespace phonglab;

namespace {

std::uint8_t unorm8(double c) {
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

Scene plain_scene(int samples) {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.samples = samples;
    return scene;
}

// A lit egg whose colour is the same everywhere: one light with an ambient part only (the "phong"
// model does not attenuate ambient), on a green background.
Scene flat_colour_scene(int samples) {
    Scene scene = plain_scene(samples);
    scene.lights.resize(1);
    scene.lights[0].ambient = glm::dvec3(0.5, 0.25, 0.75);
    scene.lights[0].diffuse = scene.lights[0].specular = glm::dvec3(0.0);
    scene.background = glm::dvec3(0.0, 1.0, 0.0);
    return scene;
}

}  // namespace

TEST_CASE("one ray per pixel is the point-sampled image: each pixel centre's hit, shaded", "[exact]") {
    // Computed here from the public pieces, pixel by pixel, as render_exact drew every image before it
    // took more rays: the two must agree to the byte.
    constexpr int kW = 61, kH = 47;
    Scene scene = plain_scene(1);
    scene.background = glm::dvec3(0.25, 0.5, 0.0);
    Image image = render_exact(scene, kW, kH);
    FrameSetup frame = frame_setup(scene, kW, kH);
    glm::dmat3 normal_matrix(frame.view);
    int mismatched = 0, hits = 0;
    for (int row = 0; row < kH; ++row)
        for (int x = 0; x < kW; ++x) {
            std::optional<SurfaceHit> hit = intersect_object(pixel_ray(frame, kW, kH, x, row), scene.object);
            glm::dvec3 colour = scene.background;
            if (hit)
                colour = shade(scene.material, frame.lights, scene.lighting.model,
                               glm::dvec3(frame.view * glm::dvec4(hit->position, 1.0)),
                               normal_matrix * hit->normal);
            hits += hit.has_value();
            const std::uint8_t* p = image.pixel(x, row);
            bool same = p[0] == unorm8(colour.r) && p[1] == unorm8(colour.g) && p[2] == unorm8(colour.b) &&
                        p[3] == (hit ? 255 : 0);
            mismatched += !same;
        }
    CHECK(hits > 100);
    CHECK(mismatched == 0);
}

TEST_CASE("4 rays per pixel: alpha in quarters at the outline, 255 inside, 0 outside", "[exact]") {
    constexpr int kSize = 64;
    Image one = render_exact(plain_scene(1), kSize, kSize);
    Image four = render_exact(plain_scene(4), kSize, kSize);
    std::set<int> levels;
    int partial = 0;
    for (int row = 0; row < kSize; ++row)
        for (int x = 0; x < kSize; ++x) {
            int alpha = four.pixel(x, row)[3];
            levels.insert(alpha);
            partial += alpha != 0 && alpha != 255;
        }
    // 0/4 … 4/4 of 255, rounded to nearest (even on the tie): 0, 64, 128, 191, 255.
    CHECK(levels == std::set<int>{0, 64, 128, 191, 255});
    CHECK(partial > 20);
    // Deep inside (all 8 neighbours covered at one ray per pixel) and far outside it is all or nothing.
    auto covered_around = [&](int x, int row, int alpha) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (one.pixel(x + dx, row + dy)[3] != alpha) return false;
        return true;
    };
    int inside = 0, outside = 0;
    for (int row = 1; row < kSize - 1; ++row)
        for (int x = 1; x < kSize - 1; ++x) {
            CAPTURE(x, row);
            if (covered_around(x, row, 255)) {
                ++inside;
                CHECK(int{four.pixel(x, row)[3]} == 255);
            } else if (covered_around(x, row, 0)) {
                ++outside;
                CHECK(int{four.pixel(x, row)[3]} == 0);
            }
        }
    CHECK(inside > 150);
    CHECK(outside > 500);
}

TEST_CASE("a partly covered pixel's colour is the mean of the rays' colours and the background's",
          "[exact]") {
    // Every hit has the same colour c, so a pixel that h of K rays hit is (h·c + (K − h)·background) / K,
    // and h is read back from alpha (h/16 of 255 rounds to 16 distinct values).
    constexpr int kSize = 48, kRays = 16;
    Scene scene = flat_colour_scene(kRays);
    const glm::dvec3 c(0.5, 0.25, 0.75), background = scene.background;
    Image image = render_exact(scene, kSize, kSize);
    int partial = 0, wrong = 0;
    for (int row = 0; row < kSize; ++row)
        for (int x = 0; x < kSize; ++x) {
            const std::uint8_t* p = image.pixel(x, row);
            int h = static_cast<int>(std::lround(p[3] / 255.0 * kRays));
            REQUIRE(int{p[3]} == unorm8(double(h) / kRays));
            partial += h > 0 && h < kRays;
            glm::dvec3 want = (double(h) * c + double(kRays - h) * background) / double(kRays);
            bool same = p[0] == unorm8(want.r) && p[1] == unorm8(want.g) && p[2] == unorm8(want.b);
            if (!same) {
                CAPTURE(x, row, h, int{p[0]}, int{p[1]}, int{p[2]});
                CHECK(same);
                ++wrong;
            }
        }
    CHECK(partial > 20);
    CHECK(wrong == 0);
}

TEST_CASE("the area average converges: 64 rays within a little of 256, 4 rays farther", "[exact]") {
    constexpr int kSize = 96;
    Image truth = render_exact(plain_scene(256), kSize, kSize);
    RenderError at_64 = render_error(render_exact(plain_scene(64), kSize, kSize), truth, nullptr, 256);
    RenderError at_4 = render_error(render_exact(plain_scene(4), kSize, kSize), truth, nullptr, 256);
    RenderError at_1 = render_error(render_exact(plain_scene(1), kSize, kSize), truth, nullptr, 256);
    CAPTURE(at_64.outline_mean, at_64.outline_p99, at_4.outline_mean, at_1.outline_mean);
    CHECK(at_64.outline_pixels > 100);
    CHECK(at_64.outline_mean < 3.0);  // 1/255 units, over the outline pixels alone
    CHECK(at_64.mean < 0.3);          // over every pixel covered in either
    CHECK(at_4.outline_mean > 2.0 * at_64.outline_mean);
    CHECK(at_1.outline_mean > 2.0 * at_4.outline_mean);
}

TEST_CASE("the exact renderer takes a square number of rays per pixel, and nothing else", "[exact]") {
    for (int k = 1; k <= 16; ++k) CHECK(offers_samples(exact_sample_counts(), k * k));
    for (int samples : {0, 2, 3, 8, 15, 17, 32, 128, 255, 257, 289, -4}) {
        CAPTURE(samples);
        CHECK_FALSE(offers_samples(exact_sample_counts(), samples));
    }
    CHECK_THROWS_AS(render_exact(plain_scene(3), 4, 4), std::invalid_argument);
    CHECK_NOTHROW(render_exact(plain_scene(9), 4, 4));
}

TEST_CASE("render_error says which truth it is against", "[exact]") {
    Image image = render_exact(plain_scene(1), 16, 16);
    CHECK(render_error(image, image).truth_samples == 1);
    CHECK(render_error(image, image).truth_name() == "point-sampled truth");
    RenderError area = render_error(image, render_exact(plain_scene(16), 16, 16), nullptr, 16);
    CHECK(area.truth_samples == 16);
    CHECK(area.truth_name() == "area-sampled truth (16 rays per pixel)");
    CHECK(area.outline_pixels > 0);
    CHECK(area.outline_mean > 0.0);
    CHECK_THROWS_AS(render_error(image, image, nullptr, 0), std::invalid_argument);
}
