// The ray intersections of ray_hit.h: where a ray enters the egg and the sphere, against points
// worked out by hand, and the rays that must report no hit (misses, rays that start inside, rays
// whose interval ends before the surface or starts past it).
#include "catch_compat.h"

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/ray_hit.h"

using namespace phonglab;

namespace {

// The egg's radius at its equator y = 0, by hand: u₀(1 − u₀) = w = 1/√32 there, and
// r = 45·w·(1 − w)·√(1 − 4w) (the same hand value the exact renderer's tests use).
double equator_radius() {
    double w = 1.0 / std::sqrt(32.0);
    return 45.0 * w * (1.0 - w) * std::sqrt(1.0 - 4.0 * w);
}

// The u of the equator on the half z ≤ 0: the smaller root of u(1 − u) = w.
double equator_u() {
    double w = 1.0 / std::sqrt(32.0);
    return (1.0 - std::sqrt(1.0 - 4.0 * w)) / 2.0;
}

}  // namespace

TEST_CASE("the parametric normal equals the implicit surface's gradient", "[exact]") {
    // At points of the surface: egg_normal_fixed(u, v) against ∇(x² + z² − r(y)²) at X(u, v), poles too.
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
        double u = k < 6 ? std::vector<double>{0.0, 1e-9, 0.25, 0.5, 1.0 - 1e-9, 1.0}[k] : unit(random);
        double v = unit(random);
        glm::dvec3 gradient = glm::normalize(egg_implicit_gradient(egg_point(u, v)));
        CAPTURE(u, v, gradient);
        CHECK(glm::distance(gradient, egg_normal_fixed(u, v)) < 1e-9);
    }
    // At hit points of rays aimed at random points of the egg from random directions: on the
    // surface, and the hit's normal is the gradient's.
    for (int k = 0; k < 500; ++k) {
        glm::dvec3 aim = egg_point(unit(random), unit(random));
        glm::dvec3 from = aim + 30.0 * glm::normalize(glm::dvec3(unit(random) - 0.5, unit(random) - 0.5,
                                                                 unit(random) - 0.5));
        Ray ray{from, aim - from, 0.0, 2.0};
        std::optional<SurfaceHit> hit = intersect_egg(ray, NormalMode::fixed);
        CAPTURE(from, aim);
        REQUIRE(hit);
        glm::dvec3 p = hit->position;
        CHECK(std::abs(std::hypot(p.x, p.z) - egg_radius_at(p.y)) < 1e-12);
        CHECK(glm::distance(glm::normalize(egg_implicit_gradient(p)), hit->normal) < 1e-8);
        CHECK(glm::dot(hit->normal, ray.direction) <= 0.0);  // entering: the normal faces the ray
    }
}

TEST_CASE("intersect_sphere: a ray down the axis enters at the pole nearest the eye", "[ray_hit]") {
    // From (0, 0, 10) along −z the sphere of radius 3 is entered at z = 3, after t = 7; with the
    // direction twice as long the same point is reached at half the t. A wrong root (the exit) would
    // give z = −3 and t = 13.
    std::optional<SurfaceHit> hit = intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, 3.0);
    REQUIRE(hit);
    CHECK(hit->t == Approx(7.0).epsilon(1e-15));
    CHECK(glm::distance(hit->position, glm::dvec3(0.0, 0.0, 3.0)) < 1e-14);
    CHECK(glm::distance(hit->normal, glm::dvec3(0.0, 0.0, 1.0)) < 1e-14);

    std::optional<SurfaceHit> twice = intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, -2.0}, 0.0, 100.0}, 3.0);
    REQUIRE(twice);
    CHECK(twice->t == Approx(3.5).epsilon(1e-15));
    CHECK(glm::distance(twice->position, glm::dvec3(0.0, 0.0, 3.0)) < 1e-14);
}

TEST_CASE("intersect_sphere: a tangent ray touches at one point and an offset ray enters off the axis",
          "[ray_hit]") {
    SECTION("tangent: the discriminant is zero and both roots are t = 10") {
        // From (0, 3, 10) along −z: |o + t·d|² = 9 + (10 − t)² = 9 only at t = 10, the point (0, 3, 0).
        std::optional<SurfaceHit> hit = intersect_sphere({{0.0, 3.0, 10.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, 3.0);
        REQUIRE(hit);
        CHECK(hit->t == Approx(10.0).epsilon(1e-15));
        CHECK(glm::distance(hit->position, glm::dvec3(0.0, 3.0, 0.0)) < 1e-14);
        CHECK(glm::distance(hit->normal, glm::dvec3(0.0, 1.0, 0.0)) < 1e-14);
    }
    SECTION("offset by 1.8: enters at z = 2.4, as 1.8² + 2.4² = 3²") {
        std::optional<SurfaceHit> hit = intersect_sphere({{1.8, 0.0, 10.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, 3.0);
        REQUIRE(hit);
        CHECK(hit->t == Approx(7.6).epsilon(1e-14));
        CHECK(glm::distance(hit->position, glm::dvec3(1.8, 0.0, 2.4)) < 1e-14);
        CHECK(glm::distance(hit->normal, glm::dvec3(0.6, 0.0, 0.8)) < 1e-14);  // the position over r
    }
}

TEST_CASE("intersect_sphere: misses and rays outside their interval report no hit", "[ray_hit]") {
    // Each ray here would meet the sphere's surface (or its line would) if the rule were ignored.
    SECTION("passing beside the sphere") {
        CHECK_FALSE(intersect_sphere({{0.0, 3.01, 10.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, 3.0));
    }
    SECTION("pointing away: both roots lie behind the origin") {
        CHECK_FALSE(intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, 1.0}, 0.0, 100.0}, 3.0));
    }
    SECTION("starting inside: the entry t = −3 is behind, and the exit is not an entry") {
        CHECK_FALSE(intersect_sphere({{0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, 3.0));
    }
    SECTION("t_max before the entry at t = 7, and t_min past it") {
        CHECK_FALSE(intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, -1.0}, 0.0, 6.9}, 3.0));
        CHECK_FALSE(intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, -1.0}, 7.1, 100.0}, 3.0));
        CHECK(intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, -1.0}, 6.9, 7.1}, 3.0));  // the bounds are kept
    }
    SECTION("a zero direction is no ray") {
        CHECK_FALSE(intersect_sphere({{0.0, 0.0, 10.0}, {0.0, 0.0, 0.0}, 0.0, 100.0}, 3.0));
    }
}

TEST_CASE("intersect_egg: a ray along the equator from +x enters at the equator's radius on the half u below 1/2",
          "[ray_hit]") {
    // From (20, 0, 0) along −x the ray enters at (r(0), 0, 0). There z = 0, which is the half z ≤ 0, so
    // u = u₀ < ½; X(u, v) = (f·cos πv, g, f·sin πv) with f = −r(0) there gives +x at v = 1.
    double r0 = equator_radius();
    std::optional<SurfaceHit> hit = intersect_egg({{20.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 0.0, 100.0}, NormalMode::fixed);
    REQUIRE(hit);
    CHECK(hit->t == Approx(20.0 - r0).epsilon(1e-13));
    CHECK(hit->position.x == Approx(r0).epsilon(1e-13));
    CHECK(hit->position.y == 0.0);
    CHECK(hit->position.z == 0.0);
    CHECK(hit->u == Approx(equator_u()).epsilon(1e-12));
    CHECK(hit->v == Approx(1.0).epsilon(1e-15));
    // The outward normal at the equator's +x side: the gradient's direction, with a positive x.
    CHECK(glm::distance(hit->normal, glm::normalize(egg_implicit_gradient(hit->position))) < 1e-9);
    CHECK(hit->normal.x > 0.0);
    CHECK(glm::distance(hit->normal, egg_normal_fixed(hit->u, hit->v)) < 1e-13);
}

TEST_CASE("intersect_egg: the top pole from above and a grazing ray at the equator's radius", "[ray_hit]") {
    SECTION("down the axis from above: the top pole (0, 5, 0), u = 1/2, the normal straight up") {
        std::optional<SurfaceHit> hit =
            intersect_egg({{0.0, 20.0, 0.0}, {0.0, -1.0, 0.0}, 0.0, 100.0}, NormalMode::fixed);
        REQUIRE(hit);
        CHECK(hit->t == Approx(15.0).epsilon(1e-15));
        CHECK(hit->position == glm::dvec3(0.0, 5.0, 0.0));
        CHECK(hit->u == Approx(0.5).epsilon(1e-15));
        CHECK(glm::distance(hit->normal, glm::dvec3(0.0, 1.0, 0.0)) < 1e-12);
    }
    SECTION("a ray along −z just inside the equator's radius hits, and just outside it misses") {
        // At y = 0 the egg's section is the circle of radius r(0); the egg is widest lower down, so
        // a ray kept at y = 0 sees only that circle.
        double r0 = equator_radius();
        std::optional<SurfaceHit> inside =
            intersect_egg({{r0 - 0.01, 0.0, 20.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, NormalMode::fixed);
        REQUIRE(inside);
        CHECK(inside->position.z == Approx(std::sqrt(r0 * r0 - (r0 - 0.01) * (r0 - 0.01))).epsilon(1e-12));
        CHECK_FALSE(intersect_egg({{r0 + 0.01, 0.0, 20.0}, {0.0, 0.0, -1.0}, 0.0, 100.0}, NormalMode::fixed));
    }
}

TEST_CASE("intersect_egg: rays that start inside or whose interval misses the entry report no hit",
          "[ray_hit]") {
    // The ray from (20, 0, 0) along −x enters at t = 20 − r(0) ≈ 16.46; each rule below hides that entry.
    const glm::dvec3 from(20.0, 0.0, 0.0), along(-1.0, 0.0, 0.0);
    SECTION("from the centre: the front surface is behind, back faces are culled") {
        CHECK_FALSE(intersect_egg({{0.0, 0.0, 0.0}, along, 0.0, 100.0}, NormalMode::fixed));
    }
    SECTION("t_max before the entry") {
        CHECK_FALSE(intersect_egg({from, along, 0.0, 16.0}, NormalMode::fixed));
    }
    SECTION("t_min past the entry: the interval starts inside the egg") {
        CHECK_FALSE(intersect_egg({from, along, 17.0, 100.0}, NormalMode::fixed));
    }
    SECTION("above the egg's slab |y| ≤ 5, and outside its bounding cylinder") {
        CHECK_FALSE(intersect_egg({{20.0, 5.01, 0.0}, along, 0.0, 100.0}, NormalMode::fixed));
        CHECK_FALSE(intersect_egg({{0.0, 20.0, kEggBoundingRadius + 0.01}, {0.0, -1.0, 0.0}, 0.0, 100.0},
                                  NormalMode::fixed));
    }
    SECTION("pointing away") {
        CHECK_FALSE(intersect_egg({from, -along, 0.0, 100.0}, NormalMode::fixed));
    }
}

TEST_CASE("intersect_egg: raw normals are the seed's raw normal at the hit's u and v", "[ray_hit]") {
    // From +z the hit lies on the half u > ½, where the raw normal points inward: the opposite of the
    // fixed one. Returning the fixed normal for NormalMode::raw would fail the first check.
    Ray ray{{0.0, 0.0, 20.0}, {0.0, 0.0, -1.0}, 0.0, 100.0};
    std::optional<SurfaceHit> fixed = intersect_egg(ray, NormalMode::fixed);
    std::optional<SurfaceHit> raw = intersect_egg(ray, NormalMode::raw);
    REQUIRE(fixed);
    REQUIRE(raw);
    CHECK(raw->u > 0.5);
    CHECK(glm::distance(raw->normal, -fixed->normal) < 1e-13);
    CHECK(glm::distance(raw->normal, egg_normal_raw(raw->u, raw->v)) == 0.0);
    CHECK(raw->t == fixed->t);  // the normal mode changes nothing of where the ray enters
}
