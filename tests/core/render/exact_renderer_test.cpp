// The exact ray-caster against values worked out by hand (the centre pixel's hit point and normal),
// the parametric normal against the implicit surface's gradient, and what it leaves out.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/lighting.h"

using namespace phonglab;

namespace {

std::uint8_t unorm8(double c) {
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

// The default camera (0, 0, 20) looking down −z; an odd size puts pixel (50, 50)'s centre on the axis.
constexpr int kSize = 101, kCentre = 50;

Scene plain_scene() {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    return scene;
}

void check_pixel_is_shade(const Scene& scene, const Image& image, int x, int row, glm::dvec3 world_point,
                          glm::dvec3 world_normal) {
    FrameSetup frame = frame_setup(scene, kSize, kSize);
    glm::dvec3 eye_point = world_point - scene.camera.eye;  // the default view is a translation only
    glm::dvec3 colour = shade(scene.material, frame.lights, scene.lighting.model, eye_point, world_normal);
    const std::uint8_t* p = image.pixel(x, row);
    CAPTURE(x, row, colour.r, colour.g, colour.b);
    CHECK(int{p[0]} == unorm8(colour.r));
    CHECK(int{p[1]} == unorm8(colour.g));
    CHECK(int{p[2]} == unorm8(colour.b));
    CHECK(int{p[3]} == 255);
}

}  // namespace

TEST_CASE("the egg's radius and u at a height match the parametric egg", "[exact]") {
    // Away from the poles, where y(u) is well conditioned: relative 1e-12 (a few ulps through a sqrt).
    for (int k = 1; k < 100; ++k) {
        double u = 0.5 * k / 100.0;
        EggProfile p = egg_profile(u);
        CAPTURE(u, p.g);
        CHECK(egg_u_at(p.g) == Approx(u).epsilon(1e-12));
        CHECK(egg_radius_at(p.g) == Approx(-p.f).epsilon(1e-12));
    }
    // The poles exactly, and the equator by hand: w = 1/√32, so 4w = 1/√2.
    CHECK(egg_u_at(-5.0) == 0.0);
    CHECK(egg_u_at(5.0) == 0.5);
    CHECK(egg_radius_at(-5.0) == 0.0);
    CHECK(egg_radius_at(5.0) == 0.0);
    double w = 1.0 / std::sqrt(32.0);
    CHECK(egg_radius_at(0.0) ==
          Approx(45.0 * w * (1.0 - w) * std::sqrt(1.0 - 1.0 / std::sqrt(2.0))).epsilon(1e-14));
    // The bound the ray-caster clips with holds everywhere.
    for (int k = 0; k <= 10000; ++k) CHECK(egg_radius_at(-5.0 + k * 1e-3) < kEggBoundingRadius);
}

TEST_CASE("the centre pixel hits the egg where the hand computation says, with that normal and colour",
          "[exact]") {
    Scene scene = plain_scene();
    // On the axis x = y = 0 the ray meets the egg at the equator y = 0 on its near side: z = r(0),
    // u = 1 − u₀ (z > 0 is the half u > ½) with u₀(1 − u₀) = w = 1/√32, v = ½.
    double w = 1.0 / std::sqrt(32.0);
    double r0 = 45.0 * w * (1.0 - w) * std::sqrt(1.0 - 4.0 * w);
    double u0 = (1.0 - std::sqrt(1.0 - 4.0 * w)) / 2.0;
    // The outward normal there: (0, f′, g′)/|(f′, g′)| at u₀ with t = −w, s = 2u₀ − 1 (see egg.cpp's
    // factored forms: f′ = −45(10t² + 8t + 1), g′ = 320·s·t); its radial part points along +z.
    double t = -w, s = 2.0 * u0 - 1.0;
    double df = -45.0 * (10.0 * t * t + 8.0 * t + 1.0), dg = 320.0 * s * t;
    glm::dvec3 normal = glm::dvec3(0.0, df, dg) / std::hypot(df, dg);

    FrameSetup frame = frame_setup(scene, kSize, kSize);
    Ray ray = pixel_ray(frame, kSize, kSize, kCentre, kCentre);
    CHECK(glm::distance(ray.origin, glm::dvec3(0.0, 0.0, 20.0)) < 1e-14);
    CHECK(ray.direction.x == 0.0);
    CHECK(ray.direction.y == 0.0);
    CHECK(ray.direction.z == Approx(-scene.camera.near).epsilon(1e-15));  // t = 1 on the near plane

    std::optional<SurfaceHit> hit = intersect_egg(ray, NormalMode::fixed);
    REQUIRE(hit);
    CHECK(hit->position.x == 0.0);
    CHECK(hit->position.y == 0.0);
    CHECK(hit->position.z == Approx(r0).epsilon(1e-13));
    CHECK(hit->t == Approx((20.0 - r0) / scene.camera.near).epsilon(1e-13));
    CHECK(hit->u == Approx(1.0 - u0).epsilon(1e-13));
    CHECK(hit->v == Approx(0.5).epsilon(1e-15));
    CHECK(glm::distance(hit->normal, normal) < 1e-13);
    CHECK(glm::distance(hit->normal, egg_normal_fixed(1.0 - u0, 0.5)) < 1e-13);
    check_pixel_is_shade(scene, render_exact(scene, kSize, kSize), kCentre, kCentre, {0.0, 0.0, r0}, normal);
}

TEST_CASE("raw normals: the hit carries the seed's raw normal, inward on the half u > 1/2", "[exact]") {
    Scene scene = plain_scene();
    scene.object.normals = NormalMode::raw;
    FrameSetup frame = frame_setup(scene, kSize, kSize);
    std::optional<SurfaceHit> fixed =
        intersect_egg(pixel_ray(frame, kSize, kSize, kCentre, kCentre), NormalMode::fixed);
    std::optional<SurfaceHit> raw =
        intersect_egg(pixel_ray(frame, kSize, kSize, kCentre, kCentre), NormalMode::raw);
    REQUIRE(fixed);
    REQUIRE(raw);
    CHECK(glm::distance(raw->normal, -fixed->normal) < 1e-13);
    CHECK(glm::distance(raw->normal, egg_normal_raw(raw->u, raw->v)) == 0.0);
    check_pixel_is_shade(scene, render_exact(scene, kSize, kSize), kCentre, kCentre, raw->position,
                         raw->normal);
}

TEST_CASE("an off-axis pixel hits the sphere where the quadratic says", "[exact]") {
    Scene scene = plain_scene();
    scene.object.shape = Shape::sphere;
    scene.object.radius = 3.0;
    const int x = 54, row = 45;  // up and to the right of the centre, on the sphere's image (radius ≈ 11 px)
    // By hand: the eye-space ray through the pixel centre, tan(35°) half-height on the near plane.
    double half = std::tan(35.0 * std::acos(-1.0) / 180.0);
    double ndc_x = 2.0 * (x + 0.5) / kSize - 1.0, ndc_y = 1.0 - 2.0 * (row + 0.5) / kSize;
    glm::dvec3 d = glm::normalize(glm::dvec3(ndc_x * half, ndc_y * half, -1.0));
    glm::dvec3 o(0.0, 0.0, 20.0);
    double b = glm::dot(o, d), c = glm::dot(o, o) - 9.0;
    double t = -b - std::sqrt(b * b - c);  // the nearer root of t² + 2bt + c = 0
    glm::dvec3 expected = o + t * d;

    FrameSetup frame = frame_setup(scene, kSize, kSize);
    std::optional<SurfaceHit> hit = intersect_sphere(pixel_ray(frame, kSize, kSize, x, row), 3.0);
    REQUIRE(hit);
    CHECK(glm::distance(hit->position, expected) < 1e-12);
    CHECK(glm::distance(hit->normal, expected / 3.0) < 1e-12);
    check_pixel_is_shade(scene, render_exact(scene, kSize, kSize), x, row, expected, expected / 3.0);
}

TEST_CASE("rays that miss, start inside or end before the egg see the background", "[exact]") {
    Scene scene = plain_scene();
    scene.background = {0.2, 0.4, 0.6};
    Image image = render_exact(scene, kSize, kSize);
    const std::uint8_t* corner = image.pixel(0, 0);
    CHECK(int{corner[0]} == 51);
    CHECK(int{corner[1]} == 102);
    CHECK(int{corner[2]} == 153);
    CHECK(int{corner[3]} == 0);

    SECTION("inside the egg: the front surface is behind the eye, back faces are culled") {
        scene.camera.eye = {0.0, 0.0, 1.0};
        Image inside = render_exact(scene, kSize, kSize);
        for (std::size_t i = 3; i < inside.rgba.size(); i += 4) REQUIRE(inside.rgba[i] == 0);
    }
    SECTION("beyond the far plane") {
        scene.camera.far = 10.0;
        Image beyond = render_exact(scene, kSize, kSize);
        for (std::size_t i = 3; i < beyond.rgba.size(); i += 4) REQUIRE(beyond.rgba[i] == 0);
    }
    SECTION("a ray along the axis from below meets the bottom pole, whose normal is straight down") {
        std::optional<SurfaceHit> hit =
            intersect_egg({{0.0, -20.0, 0.0}, {0.0, 1.0, 0.0}, 0.0, 100.0}, NormalMode::fixed);
        REQUIRE(hit);
        CHECK(hit->position == glm::dvec3(0.0, -5.0, 0.0));
        CHECK(glm::distance(hit->normal, glm::dvec3(0.0, -1.0, 0.0)) < 1e-12);
    }
}

TEST_CASE("the exact image ignores the tessellation and draws no overlays", "[exact]") {
    Scene scene = default_scene();
    scene.overlays.normals = true;
    scene.overlays.light_markers = true;
    Image with_overlays = render_exact(scene, 64, 48);
    scene.overlays = {false, 1.0, false};
    scene.object.tessellation = 8;
    CHECK(render_exact(scene, 64, 48) == with_overlays);
    CHECK_THROWS_AS(render_exact(scene, 0, 10), std::invalid_argument);
}

TEST_CASE("exact_outline_distance: a far sphere's outline is a circle of the radius worked out by hand",
          "[exact]") {
    Scene scene = plain_scene();
    scene.object.shape = Shape::sphere;
    scene.object.radius = 3.0;
    const int size = 41;  // the centre pixel's centre on the axis
    // The sphere subtends asin(3/20) from the eye; the focal length is (size/2) / tan(35°) pixels.
    double focal = size / 2.0 / std::tan(35.0 * std::acos(-1.0) / 180.0);
    double radius = focal * std::tan(std::asin(3.0 / 20.0));
    OutlineDistance outline = exact_outline_distance(scene, size, size);
    CHECK(std::abs(outline(20, 20, 0.0) - radius) <= 1.0 / 64.0);
    CHECK(outline(20, 20, radius + 0.1) <= radius + 0.1);  // not farther than the floor: says so cheaply
    // A pixel outside: its centre's distance to the circle.
    double centre_distance = std::hypot(20.0 + 7.0 - 20.0, 0.0);
    CHECK(std::abs(outline(27, 20, 0.0) - (centre_distance - radius)) <= 1.0 / 64.0);
    CHECK(outline(0, 0, 0.0) == 8.0);  // the corner is farther than the cap
}
