// The lab's egg: the profile polynomials, exact cos/sin of πv, the surface and its two normals, and
// its radius as a function of height.
#include "phonglab/core/model/egg.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "quarter_turns.h"

namespace phonglab {

EggProfile egg_profile(double u) {
    // The seed's polynomials, factored around their roots: with t = u(u − 1) and s = 2u − 1,
    //   f = −45·s·t·(t + 1),  f′ = −45·(10t² + 8t + 1),  g = 160t² − 5,  g′ = 320·s·t.
    // Each of u, u − 1 and 2u − 1 is exact near its own root (Sterbenz), so f and g′ keep their
    // relative accuracy and their exact sign and zeros at the poles u ∈ {0, ½, 1}, where the
    // expanded forms cancel to noise.
    double t = u * (u - 1.0);
    double s = 2.0 * u - 1.0;
    return {
        .f = -45.0 * s * t * (t + 1.0),
        .df = -45.0 * ((10.0 * t + 8.0) * t + 1.0),
        .g = 160.0 * t * t - 5.0,
        .dg = 320.0 * s * t,
    };
}

CosSinPi cos_sin_pi(double v) {
    // Reduce to the nearest multiple of ½ first, so that v = ½, 1, … give exact 0 and ±1.
    double half_turns = std::round(2.0 * v);
    double rest = (v - 0.5 * half_turns) * std::numbers::pi;
    auto [c, s] = add_quarter_turns(std::cos(rest), std::sin(rest),
                                    static_cast<long long>(std::fmod(half_turns, 4.0)));
    return {c, s};
}

glm::dvec3 egg_point(double u, double v) {
    EggProfile p = egg_profile(u);
    CosSinPi a = cos_sin_pi(v);
    return {p.f * a.cos, p.g, p.f * a.sin};
}

glm::dvec3 egg_du(double u, double v) {
    EggProfile p = egg_profile(u);
    CosSinPi a = cos_sin_pi(v);
    return {p.df * a.cos, p.dg, p.df * a.sin};
}

glm::dvec3 egg_dv(double u, double v) {
    EggProfile p = egg_profile(u);
    CosSinPi a = cos_sin_pi(v);
    constexpr double pi = std::numbers::pi;
    return {-pi * p.f * a.sin, 0.0, pi * p.f * a.cos};
}

glm::dvec3 egg_normal_cross(double u, double v) {
    return glm::cross(egg_du(u, v), egg_dv(u, v));
}

glm::dvec3 egg_normal_raw(double u, double v) {
    glm::dvec3 n = egg_normal_cross(u, v);
    double length = glm::length(n);
    return length > 0.0 ? n / length : glm::dvec3(0.0);
}

glm::dvec3 egg_normal_fixed(double u, double v) {
    // X_u × X_v = π·f·(g′cos πv, −f′, g′sin πv): dividing out π·f (negative for u < ½) leaves the
    // outward profile normal, which never vanishes because g′ = 0 only where f′ ≠ 0.
    EggProfile p = egg_profile(u);
    CosSinPi a = cos_sin_pi(v);
    double inverse_length = 1.0 / std::hypot(p.dg, p.df);
    return {-p.dg * inverse_length * a.cos, p.df * inverse_length, -p.dg * inverse_length * a.sin};
}

// ---- the surface of revolution ----

namespace {

// w = u(1 − u) at height y, and 1 − 4w = (2u − 1)², which cancels to noise near the top pole when
// computed as written: (1 − 4w)(1 + 4w) = 1 − 16w² = (5 − y) / 10, and 5 − y is exact there.
struct ProfileAtHeight {
    double w;
    double one_minus_4w;
};

ProfileAtHeight profile_at(double y) {
    y = std::clamp(y, -kEggHalfHeight, kEggHalfHeight);
    double w = std::sqrt((y + 5.0) / 160.0);
    return {w, (5.0 - y) / (10.0 * (1.0 + 4.0 * w))};
}

}  // namespace

double egg_radius_at(double y) {
    ProfileAtHeight p = profile_at(y);
    return 45.0 * p.w * (1.0 - p.w) * std::sqrt(p.one_minus_4w);
}

double egg_u_at(double y) {
    // u = (1 − sqrt(1 − 4w)) / 2, rewritten without the cancellation near the bottom pole.
    ProfileAtHeight p = profile_at(y);
    return 2.0 * p.w / (1.0 + std::sqrt(p.one_minus_4w));
}

glm::dvec3 egg_implicit_gradient(glm::dvec3 p) {
    // r² = 2025·(1 − 4w)·w²·(1 − w)² and dw/dy = 1 / (320w): the w of dr²/dw cancels, so
    // dr²/dy = (2025 / 160)·(1 − w)·((1 − 4w)(1 − 2w) − 2w(1 − w)) is finite at both poles.
    ProfileAtHeight h = profile_at(p.y);
    double dr2_dy =
        2025.0 / 160.0 * (1.0 - h.w) * (h.one_minus_4w * (1.0 - 2.0 * h.w) - 2.0 * h.w * (1.0 - h.w));
    return {2.0 * p.x, -dr2_dy, 2.0 * p.z};
}

}  // namespace phonglab
