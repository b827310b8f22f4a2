// The egg's maths against the seed's polynomials, finite differences and the implicit surface.
#include "catch_compat.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "glm_catch.h"
#include "phonglab/core/model/egg.h"

using namespace phonglab;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

// The seed's polynomials exactly as the lab writes them (Horner in u), to check the factored forms.
double seed_f(double u) {
    return ((((-90 * u + 225) * u - 270) * u + 180) * u - 45) * u;
}
double seed_df(double u) {
    return (((-450 * u + 900) * u - 810) * u + 360) * u - 45;
}
double seed_g(double u) {
    return (((160 * u - 320) * u + 160) * u) * u - 5;
}
double seed_dg(double u) {
    return ((640 * u - 960) * u + 320) * u;
}

// u = k/steps for k = 0 … steps.
std::vector<double> grid(int steps) {
    std::vector<double> values;
    for (int k = 0; k <= steps; ++k) values.push_back(static_cast<double>(k) / steps);
    return values;
}

// The poles, and points so close to them that a formula dividing by f or |X_u × X_v| breaks.
const std::vector<double> kNearPoles = {0.0, 1e-12, 1e-9, 1e-6, 0.5 - 1e-9, 0.5, 0.5 + 1e-9, 1.0 - 1e-9, 1.0};
const std::vector<double> kSomeV = {0.0, 0.1, 0.25, 1.0 / 3.0, 0.5, 0.7, 0.9, 1.0};

bool is_pole(double u) {
    return u == 0.0 || u == 0.5 || u == 1.0;
}

double distance(glm::dvec3 a, glm::dvec3 b) {
    return glm::length(a - b);
}

}  // namespace

TEST_CASE("egg_profile equals the seed's polynomials", "[egg]") {
    // Horner's rounding error is at most a few ε times Σ|coefficient·uᵏ| ≤ 2565 (f′'s coefficients).
    const double tolerance = 2565 * 4 * kEps;
    for (double u : grid(1000)) {
        CAPTURE(u);
        EggProfile p = egg_profile(u);
        CHECK(std::abs(p.f - seed_f(u)) <= tolerance);
        CHECK(std::abs(p.df - seed_df(u)) <= tolerance);
        CHECK(std::abs(p.g - seed_g(u)) <= tolerance);
        CHECK(std::abs(p.dg - seed_dg(u)) <= tolerance);
    }
}

TEST_CASE("egg_profile's derivatives match central differences", "[egg]") {
    // Error h²/6·max|f‴| ≤ 1e-10/6·1620 ≈ 3e-8 (g‴: 1920), plus rounding ε·|f|/h ≈ 1e-10.
    const double h = 1e-5, tolerance = 1e-7;
    for (double u : grid(200)) {
        CAPTURE(u);
        EggProfile p = egg_profile(u), lo = egg_profile(u - h), hi = egg_profile(u + h);
        CHECK(std::abs(p.df - (hi.f - lo.f) / (2 * h)) <= tolerance);
        CHECK(std::abs(p.dg - (hi.g - lo.g) / (2 * h)) <= tolerance);
    }
}

TEST_CASE("egg_profile is exact at the poles and keeps f's sign next to them", "[egg]") {
    for (double u : {0.0, 0.5, 1.0}) {
        CAPTURE(u);
        EggProfile p = egg_profile(u);
        CHECK(p.f == 0.0);
        CHECK(p.dg == 0.0);
        CHECK(p.g == (u == 0.5 ? 5.0 : -5.0));
        CHECK(p.df == (u == 0.5 ? 16.875 : -45.0));
    }
    for (double u : kNearPoles) {
        if (is_pole(u)) continue;
        CAPTURE(u);
        EggProfile p = egg_profile(u);
        CHECK((u < 0.5 ? p.f < 0.0 : p.f > 0.0));
        // Next to a pole f ≈ f′(pole)·(u − pole), to relative 1e-5 at these distances.
        double pole = std::round(2 * u) / 2;
        double expected = egg_profile(pole).df * (u - pole);
        CHECK(std::abs(p.f - expected) <= 1e-5 * std::abs(expected));
    }
}

TEST_CASE("cos_sin_pi is exact at multiples of 1/2 and accurate between", "[egg]") {
    for (int k = -4; k <= 4; ++k) {
        CAPTURE(k);
        CosSinPi a = cos_sin_pi(k / 2.0);
        const double cos_table[4] = {1, 0, -1, 0}, sin_table[4] = {0, 1, 0, -1};
        int quarter = ((k % 4) + 4) % 4;
        CHECK(a.cos == cos_table[quarter]);
        CHECK(a.sin == sin_table[quarter]);
    }
    // std::cos(π·v) carries the rounding of π·v, ≤ ε·π·|v| ≈ 1.4e-15 for |v| ≤ 2.
    for (double v : grid(97)) {
        for (double scaled : {v, 2 * v - 1}) {
            CAPTURE(scaled);
            CosSinPi a = cos_sin_pi(scaled);
            CHECK(std::abs(a.cos - std::cos(kPi * scaled)) <= 2e-15);
            CHECK(std::abs(a.sin - std::sin(kPi * scaled)) <= 2e-15);
        }
    }
}

TEST_CASE("egg_point: the poles, the seam and the size", "[egg]") {
    for (double v : kSomeV) {
        CAPTURE(v);
        CHECK(egg_point(0.0, v) == glm::dvec3(0, -5, 0));
        CHECK(egg_point(1.0, v) == glm::dvec3(0, -5, 0));
        CHECK(egg_point(0.5, v) == glm::dvec3(0, 5, 0));
    }
    // X(u, 1) = X(1 − u, 0); 1 − u is rounded (≤ ε/2), moving X by at most |X_u|·ε ≈ 1e-14.
    for (double u : grid(100)) {
        CAPTURE(u);
        CHECK(distance(egg_point(u, 1.0), egg_point(1.0 - u, 0.0)) <= 1e-13);
        CHECK(distance(egg_normal_fixed(u, 1.0), egg_normal_fixed(1.0 - u, 0.0)) <= 1e-13);
        // The raw normal flips across the seam: the two sides have f of opposite signs.
        CHECK(distance(egg_normal_raw(u, 1.0), -egg_normal_raw(1.0 - u, 0.0)) <= 1e-13);
    }
    double widest = 0.0;
    for (double u : grid(10000)) widest = std::max(widest, std::abs(egg_profile(u).f));
    CHECK(widest == Approx(3.633).margin(5e-4));  // docs/lab-tasks.md: height 10, largest radius ≈ 3.633
}

TEST_CASE("egg_du and egg_dv match central differences of egg_point", "[egg]") {
    // Truncation h²/6·|X‴| ≤ 3e-8 in u, π³h²/6·|f| ≤ 2e-9 in v; rounding ≈ ε·5/h ≈ 1e-10.
    const double h = 1e-5, tolerance = 1e-7;
    for (double u : grid(50)) {
        for (double v : kSomeV) {
            CAPTURE(u, v);
            glm::dvec3 du = (egg_point(u + h, v) - egg_point(u - h, v)) / (2 * h);
            glm::dvec3 dv = (egg_point(u, v + h) - egg_point(u, v - h)) / (2 * h);
            CHECK(distance(egg_du(u, v), du) <= tolerance);
            CHECK(distance(egg_dv(u, v), dv) <= tolerance);
        }
    }
}

TEST_CASE("egg_normal_cross is π·f·(g′cos πv, −f′, g′sin πv), zero at the poles", "[egg]") {
    for (double u : grid(64)) {
        for (double v : kSomeV) {
            CAPTURE(u, v);
            double f = seed_f(u), df = seed_df(u), dg = seed_dg(u);
            glm::dvec3 expected = kPi * f * glm::dvec3(dg * std::cos(kPi * v), -df, dg * std::sin(kPi * v));
            // Relative to |π f|·|(g′, f′)|, the size of both sides; seed_f's own rounding is ≤ 1e-11.
            double scale = kPi * std::hypot(df, dg);
            CHECK(distance(egg_normal_cross(u, v), expected) <= 1e-11 * scale);
            if (is_pole(u)) CHECK(egg_normal_cross(u, v) == glm::dvec3(0.0));
        }
    }
}

TEST_CASE("raw normals: the normalised cross product, outward below u = 1/2, inward above", "[egg]") {
    for (double u : grid(200)) {
        for (double v : kSomeV) {
            CAPTURE(u, v);
            glm::dvec3 n = egg_normal_raw(u, v), cross = egg_normal_cross(u, v);
            if (is_pole(u)) {
                CHECK(n == glm::dvec3(0.0));
                continue;
            }
            CHECK(std::abs(glm::length(n) - 1.0) <= 4 * kEps);
            CHECK(distance(n, cross / glm::length(cross)) <= 4 * kEps);
            // Outward is dot(n, X) > 0: the egg is star-shaped about the origin (see the fixed test).
            double side = glm::dot(n, egg_point(u, v));
            CHECK((u < 0.5 ? side > 0.0 : side < 0.0));
        }
    }
    for (double u : kNearPoles) {  // tiny but non-zero cross products still normalise
        if (is_pole(u)) continue;
        CAPTURE(u);
        glm::dvec3 n = egg_normal_raw(u, 0.3);
        CHECK(std::abs(glm::length(n) - 1.0) <= 4 * kEps);
    }
}

TEST_CASE("fixed normals: unit, finite, outward, and continuous at and next to the poles", "[egg]") {
    for (double u : kNearPoles) {
        for (double v : kSomeV) {
            CAPTURE(u, v);
            glm::dvec3 n = egg_normal_fixed(u, v), x = egg_point(u, v);
            REQUIRE(std::isfinite(n.x));
            REQUIRE(std::isfinite(n.y));
            REQUIRE(std::isfinite(n.z));
            CHECK(std::abs(glm::length(n) - 1.0) <= 4 * kEps);
            // At a pole X = (0, ±5, 0) lies on the axis and n must be (0, ±1, 0) exactly; next to it
            // n moves by at most max|dn/du| ≤ |g″|/|f′| ≤ 320/16.875 < 20 per unit of u.
            double pole = std::round(2 * u) / 2;
            glm::dvec3 pole_normal(0.0, pole == 0.5 ? 1.0 : -1.0, 0.0);
            if (is_pole(u))
                CHECK(n == pole_normal);
            else
                CHECK(distance(n, pole_normal) <= 20 * std::abs(u - pole));
            CHECK(glm::dot(n, x) > 0.0);
        }
    }
    // Outward means dot(n, X) > 0 because the egg is star-shaped about the origin: the angle between
    // n and X stays below 25° (cos ≥ 0.91) everywhere, poles included, so no sign can be marginal.
    // Away from the poles the horizontal parts agree too: n_xz · X_xz = −g′f/|(g′, f′)| > 0.
    for (double u : grid(400)) {
        for (double v : kSomeV) {
            CAPTURE(u, v);
            glm::dvec3 n = egg_normal_fixed(u, v), x = egg_point(u, v);
            CHECK(glm::dot(n, x) / glm::length(x) >= 0.9);
            if (!is_pole(u)) CHECK(n.x * x.x + n.z * x.z > 0.0);
            if (!is_pole(u)) CHECK(distance(n, (u < 0.5 ? 1.0 : -1.0) * egg_normal_raw(u, v)) <= 4 * kEps);
        }
    }
}

TEST_CASE("fixed normals match finite-difference normals", "[egg]") {
    // Central differences of egg_point (h = 1e-5) give X_u, X_v to relative ≈ 1e-9 (see above);
    // their normalised cross product, flipped by −sign f, is then within 1e-8 of the analytic one
    // (1.2e-9 measured). The poles are left out: there X_v → 0 and the difference is all rounding.
    const double h = 1e-5, tolerance = 1e-8;
    for (double u : grid(200)) {
        if (std::abs(u - 0.5) < 0.01 || u < 0.01 || u > 0.99) continue;
        for (double v : kSomeV) {
            CAPTURE(u, v);
            glm::dvec3 du = (egg_point(u + h, v) - egg_point(u - h, v)) / (2 * h);
            glm::dvec3 dv = (egg_point(u, v + h) - egg_point(u, v - h)) / (2 * h);
            glm::dvec3 n = glm::normalize(glm::cross(du, dv)) * (seed_f(u) < 0 ? 1.0 : -1.0);
            CHECK(distance(egg_normal_fixed(u, v), n) <= tolerance);
        }
    }
}

namespace {

// The u in [0, ½] where g(u) = y, by bisection (g rises from −5 to 5 there), to the last bit.
double invert_g(double y) {
    double lo = 0.0, hi = 0.5;
    for (int k = 0; k < 200 && lo < hi; ++k) {
        double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        (seed_g(mid) < y ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The egg is F(x, y, z) = x² + z² − f(u(y))² = 0, F < 0 inside, so ∇F/|∇F| is the outward normal:
// ∇F = (2x, −2 f f′ du/dy, 2z) with du/dy = 1/g′. Both halves u < ½ and u > ½ give the same F.
glm::dvec3 implicit_normal(glm::dvec3 x) {
    double u = invert_g(x.y);
    glm::dvec3 gradient(2 * x.x, -2 * seed_f(u) * seed_df(u) / seed_dg(u), 2 * x.z);
    return glm::normalize(gradient);
}

}  // namespace

TEST_CASE("fixed normals match the gradient of the implicit surface x² + z² = f(u(y))²", "[egg]") {
    // Bisection finds u(y) to ≈ ε·|y|/g′ ≤ 1e-15 for u ∈ [0.02, 0.48], and the seed's Horner forms
    // carry ≈ 1e-13 relative rounding in f·f′/g′ (2.4e-15 measured): 1e-12 leaves room for both.
    // Near the poles g′ → 0 and inverting g is ill-conditioned (√ε), so they are tested elsewhere.
    const double tolerance = 1e-12;
    for (double u : grid(500)) {
        if (std::abs(u - 0.5) < 0.02 || u < 0.02 || u > 0.98) continue;
        for (double v : kSomeV) {
            CAPTURE(u, v);
            CHECK(distance(egg_normal_fixed(u, v), implicit_normal(egg_point(u, v))) <= tolerance);
        }
    }
}
