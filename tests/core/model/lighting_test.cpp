// The lighting equations against hand-computed values, their edge cases, and a seeded sweep for finiteness.
#include "phonglab/core/model/lighting.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "catch_compat.h"
#include <glm/geometric.hpp>

using namespace phonglab;

namespace {

// The hand-computed values below are a few exact decimal operations; 1e-14 covers their rounding.
constexpr double kTolerance = 1e-14;

bool near(glm::dvec3 a, glm::dvec3 b, double tolerance = kTolerance) {
    return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance &&
           std::abs(a.z - b.z) <= tolerance;
}

bool finite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool in_unit_range(glm::dvec3 v) {
    return v.x >= 0.0 && v.x <= 1.0 && v.y >= 0.0 && v.y <= 1.0 && v.z >= 0.0 && v.z <= 1.0;
}

// The geometry most tests share. The point P = (0, 0, −5) faces the eye with N = (0, 0, 1), so
// V = (0, 0, 1). The light at (3, 0, −1) is at P + (3, 0, 4): d = 5, L = (0.6, 0, 0.8), N·L = 0.8.
// Attenuation (1, 0.1, 0.02) at d = 5: 1 + 0.1·5 + 0.02·25 = 1 + 0.5 + 0.5 = 2, a factor of 1/2.
const glm::dvec3 kPoint{0.0, 0.0, -5.0};
const glm::dvec3 kNormal{0.0, 0.0, 1.0};
const Attenuation kHalfAtFive{1.0, 0.1, 0.02};

PointLight light_at(glm::dvec3 position, glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular,
                    Attenuation attenuation = kHalfAtFive) {
    return {position, ambient, diffuse, specular, attenuation};
}

Material material_of(glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double shininess) {
    return {ambient, diffuse, specular, shininess};
}

LightingModelSettings settings_of(LightingModel model,
                                  AttenuationDistance distance = AttenuationDistance::light) {
    LightingModelSettings settings;
    settings.model = model;
    settings.attenuation_distance = distance;
    return settings;
}

}  // namespace

TEST_CASE("safe_normalize: unit vectors, zero for zero, no underflow or overflow", "[lighting]") {
    CHECK(near(safe_normalize({3.0, 0.0, 4.0}), {0.6, 0.0, 0.8}));
    CHECK(safe_normalize(glm::dvec3(0.0)) == glm::dvec3(0.0));
    // |v|² underflows to 0 for 1e-200 and overflows to ∞ for 1e300: a plain v / |v| gives 0 or NaN.
    CHECK(near(safe_normalize({1e-200, 0.0, 0.0}), {1.0, 0.0, 0.0}));
    CHECK(near(safe_normalize({0.0, -4.9e-324, 0.0}), {0.0, -1.0, 0.0}));  // the smallest subnormal
    CHECK(near(safe_normalize({1e300, 1e300, 0.0}), {std::sqrt(0.5), std::sqrt(0.5), 0.0}));
}

TEST_CASE("attenuation_factor: 1 / (a + b·d + c·d²), and 0 where that cannot be inverted", "[lighting]") {
    CHECK(attenuation_factor(kHalfAtFive, 5.0) == Approx(0.5).epsilon(1e-15));
    // The scene default (1, 0.05, 0.001) at d = 10: 1 + 0.5 + 0.1 = 1.6.
    CHECK(attenuation_factor(Attenuation{}, 10.0) == Approx(1.0 / 1.6).epsilon(1e-15));
    CHECK(attenuation_factor({4.0, 0.1, 0.02}, 0.0) == 0.25);  // d = 0: only the constant term
    CHECK(attenuation_factor({0.0, 0.1, 0.02}, 0.0) == 0.0);   // no constant term at d = 0
    // 0 + 0 + 1·(1e-160)² = 1e-320 is subnormal: its inverse would be +∞.
    CHECK(attenuation_factor({0.0, 0.0, 1.0}, 1e-160) == 0.0);
    // A light 10⁶ away under the default: 1 + 0.05·10⁶ + 0.001·10¹² = 1 000 050 001.
    CHECK(attenuation_factor(Attenuation{}, 1e6) == Approx(1.0 / 1000050001.0).epsilon(1e-15));
}

TEST_CASE("specular_power: max(x, 0)ⁿ with 0⁰ = 1", "[lighting]") {
    CHECK(specular_power(0.5, 2.0) == 0.25);
    CHECK(specular_power(0.0, 0.0) == 1.0);
    CHECK(specular_power(-0.5, 0.0) == 1.0);  // max(−0.5, 0)⁰ = 0⁰ = 1
    CHECK(specular_power(0.0, 20.0) == 0.0);
    CHECK(specular_power(-0.5, 3.0) == 0.0);  // never pow of a negative base
    CHECK(specular_power(1.0, 10000.0) == 1.0);
    CHECK(specular_power(0.8, 10000.0) == 0.0);  // 0.8¹⁰⁰⁰⁰ ≈ 10⁻⁹⁶⁹ underflows to 0, not NaN
}

TEST_CASE("phong: each term by hand", "[lighting]") {
    PointLight light = light_at({3.0, 0.0, -1.0}, {0.2, 0.4, 0.1}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5});
    SECTION("ambient: ka·Ia, not attenuated") {
        // ka·Ia = (0.5·0.2, 0.25·0.4, 1·0.1) = (0.1, 0.1, 0.1)
        Material m = material_of({0.5, 0.25, 1.0}, glm::dvec3(0.0), glm::dvec3(0.0), 20.0);
        CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.1, 0.1, 0.1}));
    }
    SECTION("diffuse: kd·Id·(N·L) / 2") {
        // kd·Id·0.8 / 2 = (1, 0.5, 0.25)·0.8·0.8 / 2 = (0.32, 0.16, 0.08)
        Material m = material_of(glm::dvec3(0.0), {1.0, 0.5, 0.25}, glm::dvec3(0.0), 20.0);
        CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.32, 0.16, 0.08}));
    }
    SECTION("specular: ks·Is·(R·V)ⁿ / 2") {
        // R = 2·0.8·(0, 0, 1) − (0.6, 0, 0.8) = (−0.6, 0, 0.8); R·V = 0.8; n = 2: 0.64.
        // ks·Is·0.64 / 2 = (1, 0.5, 0)·0.5·0.64 / 2 = (0.16, 0.08, 0)
        Material m = material_of(glm::dvec3(0.0), glm::dvec3(0.0), {1.0, 0.5, 0.0}, 2.0);
        CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.16, 0.08, 0.0}));
    }
    SECTION("all three, through shade()") {
        // (0.1, 0.1, 0.1) + (0.32, 0.16, 0.08) + (0.16, 0.08, 0) = (0.58, 0.34, 0.18)
        Material m = material_of({0.5, 0.25, 1.0}, {1.0, 0.5, 0.25}, {1.0, 0.5, 0.0}, 2.0);
        std::vector<PointLight> lights{light};
        CHECK(near(shade(m, lights, settings_of(LightingModel::phong), kPoint, kNormal), {0.58, 0.34, 0.18}));
    }
}

TEST_CASE("fixed-function: each term by hand", "[lighting]") {
    PointLight light = light_at({3.0, 0.0, -1.0}, {0.2, 0.4, 0.1}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5});
    SECTION("ambient: att·ka·Ia") {
        // (0.1, 0.1, 0.1) / 2 = (0.05, 0.05, 0.05)
        Material m = material_of({0.5, 0.25, 1.0}, glm::dvec3(0.0), glm::dvec3(0.0), 20.0);
        CHECK(near(fixed_function_light(m, light, kPoint, kNormal), {0.05, 0.05, 0.05}));
    }
    SECTION("diffuse: att·(N·L)·kd·Id") {
        Material m = material_of(glm::dvec3(0.0), {1.0, 0.5, 0.25}, glm::dvec3(0.0), 20.0);
        CHECK(near(fixed_function_light(m, light, kPoint, kNormal), {0.32, 0.16, 0.08}));
    }
    SECTION("specular: att·(N·H)ⁿ·ks·Is with the infinite viewer") {
        // L + (0, 0, 1) = (0.6, 0, 1.8), |·|² = 3.6; N·H = 1.8 / √3.6; n = 2: 3.24 / 3.6 = 0.9.
        // 0.9·(1, 0.5, 0)·0.5 / 2 = (0.225, 0.1125, 0)
        Material m = material_of(glm::dvec3(0.0), glm::dvec3(0.0), {1.0, 0.5, 0.0}, 2.0);
        CHECK(near(fixed_function_light(m, light, kPoint, kNormal), {0.225, 0.1125, 0.0}));
    }
    SECTION("global ambient ka·Ga plus the light, through shade()") {
        // ka·Ga = (0.5, 0.25, 1)·0.2 = (0.1, 0.05, 0.2); plus the three terms above, channel by channel:
        // 0.1 + 0.05 + 0.32 + 0.225 = 0.695, 0.05 + 0.05 + 0.16 + 0.1125 = 0.3725, 0.2 + 0.05 + 0.08 = 0.33
        Material m = material_of({0.5, 0.25, 1.0}, {1.0, 0.5, 0.25}, {1.0, 0.5, 0.0}, 2.0);
        std::vector<PointLight> lights{light};
        CHECK(near(shade(m, lights, settings_of(LightingModel::fixed_function), kPoint, kNormal),
                   {0.695, 0.3725, 0.33}));
    }
}

TEST_CASE("global ambient: fixed-function only", "[lighting]") {
    Material m = material_of({0.5, 1.0, 0.25}, glm::dvec3(1.0), glm::dvec3(1.0), 20.0);
    LightingModelSettings fixed = settings_of(LightingModel::fixed_function);
    fixed.global_ambient = {0.2, 0.4, 0.8};
    LightingModelSettings phong = settings_of(LightingModel::phong);
    phong.global_ambient = {0.2, 0.4, 0.8};
    // No lights: ka·Ga = (0.1, 0.4, 0.2) for fixed-function, black for phong.
    CHECK(near(shade(m, {}, fixed, kPoint, kNormal), {0.1, 0.4, 0.2}));
    CHECK(shade(m, {}, phong, kPoint, kNormal) == glm::dvec3(0.0));
}

TEST_CASE("attenuation distance: viewer uses the distance to the eye", "[lighting]") {
    // P = (0, 0, −10), light at (3, 0, −6): d to the light 5 (factor 1/2), d to the eye 10:
    // 1 + 0.1·10 + 0.02·100 = 4 (factor 1/4). N·L = 0.8, kd·Id = 1: diffuse 0.4 or 0.2.
    glm::dvec3 point{0.0, 0.0, -10.0};
    PointLight light = light_at({3.0, 0.0, -6.0}, glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0));
    Material m = material_of(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), 20.0);
    CHECK(near(phong_light(m, light, point, kNormal, AttenuationDistance::light), glm::dvec3(0.4)));
    CHECK(near(phong_light(m, light, point, kNormal, AttenuationDistance::viewer), glm::dvec3(0.2)));
    std::vector<PointLight> lights{light};
    CHECK(
        near(shade(m, lights, settings_of(LightingModel::phong, AttenuationDistance::viewer), point, kNormal),
             glm::dvec3(0.2)));
    // fixed-function always attenuates by the distance to the light, whatever the setting says.
    CHECK(near(shade(m, lights, settings_of(LightingModel::fixed_function, AttenuationDistance::viewer),
                     point, kNormal),
               glm::dvec3(0.4)));  // ka = 0, so no global ambient
}

TEST_CASE("no highlight where N·L <= 0, even with shininess 0", "[lighting]") {
    Material m = material_of(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 20.0);
    for (double shininess : {0.0, 1.0, 20.0}) {
        m.shininess = shininess;
        CAPTURE(shininess);
        // N·L = 0 exactly: light at P + (5, 0, 0), L = (1, 0, 0); phong's R = −L gives R·V = 0, 0⁰ = 1.
        PointLight grazing = light_at({5.0, 0.0, -5.0}, glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0));
        CHECK(phong_light(m, grazing, kPoint, kNormal, AttenuationDistance::light) == glm::dvec3(0.0));
        CHECK(fixed_function_light(m, grazing, kPoint, kNormal) == glm::dvec3(0.0));
        // Phong, N·L < 0 yet R·V > 0: N = (0.6, 0, −0.8), light at the eye (L = V = (0, 0, 1)):
        // N·L = −0.8, R·V = 2(N·L)(N·V) − L·V = 2·0.64 − 1 = 0.28 > 0; s = 0 must remove it.
        PointLight at_eye = light_at(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0));
        CHECK(phong_light(m, at_eye, kPoint, {0.6, 0.0, -0.8}, AttenuationDistance::light) ==
              glm::dvec3(0.0));
        // Fixed-function, N·L < 0 yet N·H > 0: L = (1, 0, 0), N = (−0.6, 0, 0.8): N·L = −0.6,
        // H = (1, 0, 1)/√2, N·H = 0.2/√2 > 0; f = 0 must remove it.
        CHECK(fixed_function_light(m, grazing, kPoint, {-0.6, 0.0, 0.8}) == glm::dvec3(0.0));
    }
}

TEST_CASE("shininess 0: no NaN, 0⁰ = 1 on the lit side", "[lighting]") {
    Material m = material_of(glm::dvec3(0.0), glm::dvec3(0.0), {1.0, 0.5, 0.25}, 0.0);
    // R·V = 0.8 > 0: 0.8⁰ = 1, so ks·Is / 2 = (1, 0.5, 0.25)·0.5 / 2.
    PointLight light = light_at({3.0, 0.0, -1.0}, glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.5));
    CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.25, 0.125, 0.0625}));
    CHECK(near(fixed_function_light(m, light, kPoint, kNormal), {0.25, 0.125, 0.0625}));
    // N = (1, 0, 0), light at P + (5, 0, 5): L = (1, 0, 1)/√2, N·L > 0, R = (1, 0, −1)/√2, R·V < 0:
    // max(R·V, 0)⁰ = 0⁰ = 1, with attenuation 1 (a = 1 only).
    PointLight beside =
        light_at({5.0, 0.0, 0.0}, glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), {1.0, 0.0, 0.0});
    CHECK(
        near(phong_light(m, beside, kPoint, {1.0, 0.0, 0.0}, AttenuationDistance::light), {1.0, 0.5, 0.25}));
}

TEST_CASE("shininess 128 and 10 000", "[lighting]") {
    Material m = material_of(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 128.0);
    PointLight oblique = light_at({3.0, 0.0, -1.0}, glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0));
    PointLight at_eye = light_at(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0));
    // Phong: R·V = 0.8, 0.8¹²⁸ = 3.940200619639476e-13 (python: 0.8**128), halved by attenuation.
    CHECK(phong_light(m, oblique, kPoint, kNormal, AttenuationDistance::light).x ==
          Approx(3.940200619639476e-13 / 2).epsilon(1e-12));
    // Fixed-function: (N·H)² = 0.9, (N·H)¹²⁸ = 0.9⁶⁴ = 0.0011790184577738603, halved.
    CHECK(fixed_function_light(m, oblique, kPoint, kNormal).x ==
          Approx(0.0011790184577738603 / 2).epsilon(1e-12));
    for (double shininess : {128.0, 10000.0}) {
        m.shininess = shininess;
        CAPTURE(shininess);
        // Light at the eye, 5 away: R = V and H = N, so the highlight is 1 at any n, halved.
        CHECK(near(phong_light(m, at_eye, kPoint, kNormal, AttenuationDistance::light), glm::dvec3(0.5)));
        CHECK(near(fixed_function_light(m, at_eye, kPoint, kNormal), glm::dvec3(0.5)));
    }
    // 0.8¹⁰⁰⁰⁰ ≈ 10⁻⁹⁶⁹ underflows to exactly 0; (N·H)¹⁰⁰⁰⁰ = 0.9⁵⁰⁰⁰ does not:
    // 1.631350185342827e-229 (python: 0.9**5000).
    CHECK(phong_light(m, oblique, kPoint, kNormal, AttenuationDistance::light) == glm::dvec3(0.0));
    CHECK(fixed_function_light(m, oblique, kPoint, kNormal).x ==
          Approx(1.631350185342827e-229 / 2).epsilon(1e-9));
}

TEST_CASE("light exactly at the point: d = 0, L = 0, no diffuse, no highlight", "[lighting]") {
    Material m = material_of({0.5, 0.25, 1.0}, glm::dvec3(1.0), glm::dvec3(1.0), 20.0);
    for (double shininess : {0.0, 20.0}) {
        m.shininess = shininess;
        CAPTURE(shininess);
        SECTION("with a constant term: factor 1/a = 1") {
            PointLight light = light_at(kPoint, {0.2, 0.4, 0.1}, glm::dvec3(1.0), glm::dvec3(1.0));
            CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.1, 0.1, 0.1}));
            CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::viewer), {0.1, 0.1, 0.1}));
            CHECK(near(fixed_function_light(m, light, kPoint, kNormal), {0.1, 0.1, 0.1}));
        }
        SECTION("without a constant term: factor 0, and phong's ambient is not attenuated") {
            PointLight light =
                light_at(kPoint, {0.2, 0.4, 0.1}, glm::dvec3(1.0), glm::dvec3(1.0), {0.0, 0.1, 0.02});
            CHECK(near(phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {0.1, 0.1, 0.1}));
            CHECK(fixed_function_light(m, light, kPoint, kNormal) == glm::dvec3(0.0));
        }
    }
}

TEST_CASE("a light 10⁶ away", "[lighting]") {
    Material m = material_of(glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0), 20.0);
    // Straight above the point along N: d = 10⁶, L = R = V = N, so diffuse = specular = 1;
    // the default attenuation at 10⁶ is 1 / 1 000 050 001 (see attenuation_factor).
    PointLight above =
        light_at({0.0, 0.0, 1e6 - 5.0}, glm::dvec3(0.1), glm::dvec3(1.0), glm::dvec3(1.0), Attenuation{});
    CHECK(phong_light(m, above, kPoint, kNormal, AttenuationDistance::light).x ==
          Approx(0.1 + 2.0 / 1000050001.0).epsilon(1e-15));
    // Diagonal, not attenuated: L = (1, 0, 1)/√2 to full precision, diffuse N·L = √½.
    PointLight diagonal =
        light_at({1e6, 0.0, 1e6 - 5.0}, glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), {1.0, 0.0, 0.0});
    CHECK(phong_light(m, diagonal, kPoint, kNormal, AttenuationDistance::light).x ==
          Approx(std::sqrt(0.5)).epsilon(1e-15));
    CHECK(fixed_function_light(m, diagonal, kPoint, kNormal).x == Approx(std::sqrt(0.5)).epsilon(1e-15));
}

TEST_CASE("L = −V: the light straight behind the point", "[lighting]") {
    // Light at (0, 0, −10), P at (0, 0, −5): L = (0, 0, −1) = −V, d = 5 (factor 1/2); N = (0, 0, −1), N·L
    // = 1.
    glm::dvec3 away{0.0, 0.0, -1.0};
    PointLight behind = light_at({0.0, 0.0, -10.0}, glm::dvec3(0.2), glm::dvec3(0.8), glm::dvec3(1.0));
    Material m = material_of(glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0), 20.0);
    // Phong: R = 2N − L = (0, 0, −1), R·V = −1: no highlight. 0.2 + 0.8/2 = 0.6.
    CHECK(near(phong_light(m, behind, kPoint, away, AttenuationDistance::light), glm::dvec3(0.6)));
    // Fixed-function: L + (0, 0, 1) = 0, no highlight at any n. (0.2 + 0.8)/2 = 0.5.
    CHECK(near(fixed_function_light(m, behind, kPoint, away), glm::dvec3(0.5)));
    m.shininess = 0.0;
    CHECK(near(fixed_function_light(m, behind, kPoint, away), glm::dvec3(0.5)));
    // Phong with n = 0 keeps its definition: s = 1 and max(−1, 0)⁰ = 1, so 0.6 + 1/2.
    CHECK(near(phong_light(m, behind, kPoint, away, AttenuationDistance::light), glm::dvec3(1.1)));
}

TEST_CASE("several lights summing above 1 clamp per channel", "[lighting]") {
    // Three lights at the eye with no falloff: N·L = 1 each, diffuse (0.5, 0.3, 0.1) each, sum (1.5, 0.9,
    // 0.3).
    Material m = material_of(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), 20.0);
    PointLight light =
        light_at(glm::dvec3(0.0), glm::dvec3(0.0), {0.5, 0.3, 0.1}, glm::dvec3(0.0), {1.0, 0.0, 0.0});
    std::vector<PointLight> lights(3, light);
    CHECK(near(3.0 * phong_light(m, light, kPoint, kNormal, AttenuationDistance::light), {1.5, 0.9, 0.3}));
    for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
        CAPTURE(static_cast<int>(model));
        CHECK(near(shade(m, lights, settings_of(model), kPoint, kNormal), {1.0, 0.9, 0.3}));
    }
}

TEST_CASE("shade renormalises the normal, and the zero normal gives the ambient terms only", "[lighting]") {
    Material m =
        material_of({0.5, 0.25, 1.0}, glm::dvec3(1.0), glm::dvec3(1.0), 0.0);  // n = 0: 0⁰ must not leak
    PointLight light = light_at({3.0, 0.0, -1.0}, {0.2, 0.4, 0.1}, glm::dvec3(0.8), glm::dvec3(1.0));
    std::vector<PointLight> lights{light};
    LightingModelSettings phong = settings_of(LightingModel::phong);
    LightingModelSettings fixed = settings_of(LightingModel::fixed_function);
    // A long normal lights exactly as the unit one.
    CHECK(near(shade(m, lights, phong, kPoint, 7.0 * kNormal), shade(m, lights, phong, kPoint, kNormal)));
    // The zero normal (raw normals at the egg's poles): phong ka·Ia = (0.1, 0.1, 0.1);
    // fixed-function ka·Ga + att·ka·Ia = (0.1, 0.05, 0.2) + (0.05, 0.05, 0.05).
    CHECK(near(shade(m, lights, phong, kPoint, glm::dvec3(0.0)), {0.1, 0.1, 0.1}));
    CHECK(near(shade(m, lights, fixed, kPoint, glm::dvec3(0.0)), {0.15, 0.1, 0.25}));
}

TEST_CASE("every output finite and within 0 to 1 over a seeded random sweep", "[lighting]") {
    std::mt19937_64 rng(0x5eed1ab);  // fixed seed: a failure names its iteration and reproduces
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto one_in = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng) == 0; };
    auto vec = [&](double lo, double hi) {
        return glm::dvec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi));
    };
    constexpr int kIterations = 20000;
    int failures = 0;
    for (int i = 0; i < kIterations && failures < 10; ++i) {
        Material m = material_of(vec(0, 1), vec(0, 1), vec(0, 1), one_in(10) ? 0.0 : uniform(0.0, 10000.0));
        glm::dvec3 position = one_in(20) ? glm::dvec3(0.0) : vec(-100, 100);
        glm::dvec3 normal = one_in(20) ? glm::dvec3(0.0) : vec(-1, 1) * std::pow(10.0, uniform(-3, 3));
        std::vector<PointLight> lights(std::uniform_int_distribution<int>(0, kMaxLights)(rng));
        for (PointLight& light : lights) {
            glm::dvec3 where = one_in(10) ? position : one_in(20) ? glm::dvec3(0.0) : vec(-100, 100);
            Attenuation attenuation{one_in(5) ? 0.0 : uniform(0, 1), uniform(0, 1), uniform(0, 1)};
            light = light_at(where, vec(0, 1), vec(0, 1), vec(0, 1), attenuation);
        }
        for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
            for (AttenuationDistance distance : {AttenuationDistance::light, AttenuationDistance::viewer}) {
                LightingModelSettings settings = settings_of(model, distance);
                settings.global_ambient = vec(0, 1);
                glm::dvec3 color = shade(m, lights, settings, position, normal);
                bool ok = finite(color) && in_unit_range(color);
                for (const PointLight& light : lights) {
                    glm::dvec3 share = model == LightingModel::phong
                                           ? phong_light(m, light, position, safe_normalize(normal), distance)
                                           : fixed_function_light(m, light, position, safe_normalize(normal));
                    ok = ok && finite(share) && share.x >= 0.0 && share.y >= 0.0 && share.z >= 0.0;
                }
                if (!ok) {
                    ++failures;
                    FAIL_CHECK("iteration " << i << ", model " << static_cast<int>(model) << ", distance "
                                            << static_cast<int>(distance) << ", shininess " << m.shininess
                                            << ", position (" << position.x << ", " << position.y << ", "
                                            << position.z << "), normal (" << normal.x << ", " << normal.y
                                            << ", " << normal.z << "), color (" << color.x << ", " << color.y
                                            << ", " << color.z << ")");
                }
            }
        }
    }
    CHECK(failures == 0);
}
