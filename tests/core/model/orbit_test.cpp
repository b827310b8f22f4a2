// The light and camera orbit: exact angles, exact wrapping, round trips, and a million mouse drags.
#include "phonglab/core/model/orbit.h"

#include <cmath>
#include <numbers>
#include <random>

#include "catch_compat.h"

using namespace phonglab;

namespace {

// The angular distance between two angles in degrees, through the wrap.
double angle_between(double a, double b) {
    return std::abs(wrap_degrees(a - b));
}

bool wrapped(double degrees) {
    return degrees >= -180.0 && degrees < 180.0;
}

}  // namespace

TEST_CASE("cos_sin_deg is exact at every multiple of 90 degrees", "[orbit]") {
    const double expected_cos[4] = {1.0, 0.0, -1.0, 0.0};
    const double expected_sin[4] = {0.0, 1.0, 0.0, -1.0};
    for (long long k = -1000; k <= 1000; ++k) {
        CosSinDeg cs = cos_sin_deg(90.0 * static_cast<double>(k));
        int quarter = static_cast<int>(((k % 4) + 4) % 4);
        CAPTURE(k);
        CHECK(cs.cos == expected_cos[quarter]);
        CHECK(cs.sin == expected_sin[quarter]);
    }
    // 9·10¹⁶ = 90·10¹⁵ is a double exactly, and 10¹⁵ quarter turns is a whole number of turns.
    CosSinDeg far = cos_sin_deg(9e16);
    CHECK(far.cos == 1.0);
    CHECK(far.sin == 0.0);
}

TEST_CASE("cos_sin_deg matches std::cos and std::sin elsewhere", "[orbit]") {
    std::mt19937_64 rng(90);
    std::uniform_real_distribution<double> angle(-720.0, 720.0);
    for (int i = 0; i < 10000; ++i) {
        double degrees = angle(rng);
        double radians = degrees * std::numbers::pi / 180.0;
        CosSinDeg cs = cos_sin_deg(degrees);
        CAPTURE(degrees);
        // std::cos of the converted angle carries the conversion's error, ~|radians|·2⁻⁵³ ≤ 1.4e-15.
        CHECK(std::abs(cs.cos - std::cos(radians)) <= 4e-15);
        CHECK(std::abs(cs.sin - std::sin(radians)) <= 4e-15);
        CHECK(std::abs(cs.cos * cs.cos + cs.sin * cs.sin - 1.0) <= 4e-16);
    }
}

TEST_CASE("cos_sin_deg of a non-finite angle is NaN, not undefined behaviour", "[orbit]") {
    for (double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()}) {
        CAPTURE(bad);
        CosSinDeg cs = cos_sin_deg(bad);
        CHECK(std::isnan(cs.cos));
        CHECK(std::isnan(cs.sin));
    }
}

TEST_CASE("wrap_degrees wraps exactly, into -180 up to but not including 180", "[orbit]") {
    CHECK(wrap_degrees(0.0) == 0.0);
    CHECK(wrap_degrees(180.0) == -180.0);
    CHECK(wrap_degrees(-180.0) == -180.0);
    CHECK(wrap_degrees(360.0) == 0.0);
    CHECK(wrap_degrees(540.0) == -180.0);
    CHECK(wrap_degrees(-190.0) == 170.0);
    CHECK(wrap_degrees(725.5) == 5.5);
    CHECK(wrap_degrees(std::nextafter(180.0, 0.0)) == std::nextafter(180.0, 0.0));
    CHECK(wrap_degrees(std::nextafter(-180.0, -360.0)) == std::nextafter(180.0, 0.0));
    // An angle already in range keeps every bit; adding 180 first would round 0.1 and lose 1e-20.
    CHECK(wrap_degrees(0.1) == 0.1);
    CHECK(wrap_degrees(1e-20) == 1e-20);
    CHECK(wrap_degrees(-1e-20) == -1e-20);
    CHECK(wrapped(wrap_degrees(1e300)));
    CHECK(std::isnan(wrap_degrees(std::numeric_limits<double>::infinity())));

    std::mt19937_64 rng(180);
    std::uniform_real_distribution<double> in_range(-180.0, 180.0), any(-1e6, 1e6);
    std::uniform_int_distribution<int> halvings(0, 40);  // small angles with all 53 bits in use
    for (int i = 0; i < 10000; ++i) {
        double inside = std::ldexp(in_range(rng), -halvings(rng)), degrees = any(rng);
        double result = wrap_degrees(degrees);
        CAPTURE(inside, degrees, result);
        CHECK(wrap_degrees(inside) == inside);
        CHECK(wrapped(result));
        // degrees − result is a whole number of turns, checked in 64-bit-mantissa long double,
        // where both products and differences here are exact.
        long double turns = std::round((static_cast<long double>(degrees) - result) / 360.0L);
        CHECK(static_cast<long double>(degrees) - 360.0L * turns == static_cast<long double>(result));
    }
}

TEST_CASE("orbit_offset at known angles", "[orbit]") {
    constexpr double r = 10.0;
    auto offset = [](double theta, double phi) { return orbit_offset({r, theta, phi}); };
    CHECK(offset(90.0, 0.0) == glm::dvec3(0.0, 0.0, r));  // the default light: on the +z axis, exactly
    CHECK(offset(0.0, 0.0) == glm::dvec3(r, 0.0, 0.0));
    CHECK(offset(180.0, 0.0) == glm::dvec3(-r, 0.0, 0.0));
    CHECK(offset(-90.0, 0.0) == glm::dvec3(0.0, 0.0, -r));
    CHECK(offset(30.0, 90.0) == glm::dvec3(0.0, r, 0.0));
    CHECK(offset(30.0, -90.0) == glm::dvec3(0.0, -r, 0.0));
    CHECK(offset(450.0, 360.0) == glm::dvec3(0.0, 0.0, r));
    // cos 45° = sin 45° = √½ to one rounding; cos 60° = ½, sin 60° = √¾: 1e-15 allows a few ulps at r = 10.
    glm::dvec3 diagonal = offset(45.0, 0.0);
    CHECK(diagonal.x == Approx(r * std::sqrt(0.5)).epsilon(1e-15));
    CHECK(diagonal.y == 0.0);
    CHECK(diagonal.z == Approx(r * std::sqrt(0.5)).epsilon(1e-15));
    glm::dvec3 raised = offset(0.0, 30.0);
    CHECK(raised.x == Approx(r * std::sqrt(0.75)).epsilon(1e-15));
    CHECK(raised.y == Approx(r * 0.5).epsilon(1e-15));
    CHECK(raised.z == 0.0);
}

TEST_CASE("orbit_from_offset round trips with orbit_offset", "[orbit]") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> theta(-180.0, 180.0), phi(-89.999, 89.999), radius(0.1, 100.0);
    for (int i = 0; i < 10000; ++i) {
        Orbit orbit{radius(rng), theta(rng), phi(rng)};
        glm::dvec3 offset = orbit_offset(orbit);
        Orbit back = orbit_from_offset(offset);
        CAPTURE(orbit.radius, orbit.theta_deg, orbit.phi_deg, back.radius, back.theta_deg, back.phi_deg);
        // Each offset component carries a few ulps of relative error; atan2 turns that into ~1e-16 rad.
        CHECK(back.radius == Approx(orbit.radius).epsilon(1e-15));
        CHECK(angle_between(back.theta_deg, orbit.theta_deg) <= 1e-11);
        CHECK(std::abs(back.phi_deg - orbit.phi_deg) <= 1e-11);
        CHECK(wrapped(back.theta_deg));
        glm::dvec3 again = orbit_offset(back);
        CHECK(std::abs(again.x - offset.x) <= 1e-14 * orbit.radius);
        CHECK(std::abs(again.y - offset.y) <= 1e-14 * orbit.radius);
        CHECK(std::abs(again.z - offset.z) <= 1e-14 * orbit.radius);
    }
    Orbit pole = orbit_from_offset({0.0, 3.0, 0.0});
    CHECK(pole.radius == 3.0);
    CHECK(pole.phi_deg == 90.0);
    Orbit behind = orbit_from_offset({-2.0, 0.0, 0.0});  // atan2 gives +180: wrapped to −180
    CHECK(behind.theta_deg == -180.0);
}

TEST_CASE("a million drags one way and back return to the start and stay wrapped", "[orbit]") {
    const Orbit start{10.0, 90.0, 0.0};
    const double step = pix2angle_deg(800);  // 0.45° a pixel
    constexpr int kDrags = 1000000;
    // Every drag rounds one sum below 256 in magnitude: at most half an ulp there, 2⁻⁴⁶; wrapping is
    // exact. So 10⁶ drags drift at most 10⁶·2⁻⁴⁶ ≈ 1.4e-8°, and the way back as much again.
    const double one_way = kDrags * std::ldexp(1.0, -46);
    Orbit orbit = start;
    bool always_wrapped = true;
    for (int i = 0; i < kDrags; ++i) {
        orbit = orbit_dragged(orbit, 1.0, 1.0, step);
        always_wrapped = always_wrapped && wrapped(orbit.theta_deg) && wrapped(orbit.phi_deg);
    }
    CHECK(always_wrapped);
    // 10⁶ · 0.45° = 450 000° = 1250 whole turns: back where it began.
    INFO("after +1 px ×10⁶: theta " << orbit.theta_deg << ", phi " << orbit.phi_deg);
    CHECK(angle_between(orbit.theta_deg, start.theta_deg) <= one_way);
    CHECK(angle_between(orbit.phi_deg, start.phi_deg) <= one_way);
    for (int i = 0; i < kDrags; ++i) {
        orbit = orbit_dragged(orbit, -1.0, -1.0, step);
        always_wrapped = always_wrapped && wrapped(orbit.theta_deg) && wrapped(orbit.phi_deg);
    }
    CHECK(always_wrapped);
    INFO("after −1 px ×10⁶: theta " << orbit.theta_deg << ", phi " << orbit.phi_deg);
    CHECK(angle_between(orbit.theta_deg, start.theta_deg) <= 2.0 * one_way);
    CHECK(angle_between(orbit.phi_deg, start.phi_deg) <= 2.0 * one_way);
    CHECK(orbit.radius == start.radius);
}

TEST_CASE("orbit_dragged moves theta by dx and phi by dy", "[orbit]") {
    Orbit moved = orbit_dragged({5.0, 90.0, 0.0}, 100.0, -20.0, 0.45);  // +45°, −9°
    CHECK(moved.theta_deg == 135.0);
    CHECK(moved.phi_deg == -9.0);
    CHECK(moved.radius == 5.0);
    // 215° wraps to −145°; 94° stays, beyond the pole.
    Orbit over = orbit_dragged({5.0, 170.0, 85.0}, 100.0, 20.0, 0.45);
    CHECK(over.theta_deg == -145.0);
    CHECK(over.phi_deg == 94.0);
    Orbit far = orbit_dragged({5.0, 0.0, 0.0}, 1e12, 0.0, 0.45);
    CHECK(wrapped(far.theta_deg));
}

TEST_CASE("pix2angle is 360 degrees over the width, and 0 for an empty window", "[orbit]") {
    CHECK(pix2angle_deg(800) == 0.45);
    CHECK(pix2angle_deg(360) == 1.0);
    CHECK(pix2angle_deg(1) == 360.0);
    CHECK(pix2angle_deg(0) == 0.0);
    CHECK(pix2angle_deg(-640) == 0.0);
    Orbit still = orbit_dragged({10.0, 12.0, 34.0}, 500.0, 500.0, pix2angle_deg(0));
    CHECK(still.theta_deg == 12.0);
    CHECK(still.phi_deg == 34.0);
}
