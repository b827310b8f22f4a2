// The terms shade() adds up: by hand for one light, and over a seeded sweep for both models, the base
// plus the lights' contributions, clamped, is shade()'s colour bit for bit.
#include <cmath>
#include <random>
#include <vector>

#include "catch_compat.h"
#include <glm/common.hpp>
#include "phonglab/core/model/lighting.h"

using namespace phonglab;

namespace {

// The point P = (0, 0, −5) faces the eye with N = (0, 0, 1); the light at (3, 0, −1) is at
// P + (3, 0, 4): d = 5, L = (0.6, 0, 0.8), N·L = 0.8, R = (−0.6, 0, 0.8), R·V = 0.8, and
// attenuation (1, 0.1, 0.02) gives 1 / (1 + 0.5 + 0.5) = 1/2.
const glm::dvec3 kPoint{0.0, 0.0, -5.0};
const glm::dvec3 kNormal{0.0, 0.0, 1.0};
const PointLight kLight{{3.0, 0.0, -1.0}, {0.2, 0.4, 0.1}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5}, {1.0, 0.1, 0.02}};
const Material kMaterial{{0.5, 0.25, 1.0}, {1.0, 0.5, 0.25}, {1.0, 0.5, 0.0}, 2.0};

glm::dvec3 random_vec(std::mt19937& rng, double lo, double hi) {
    std::uniform_real_distribution<double> d(lo, hi);
    return {d(rng), d(rng), d(rng)};
}

}  // namespace

TEST_CASE("lighting terms: phong by hand", "[lighting][terms]") {
    LightTerms t = phong_light_terms(kMaterial, kLight, kPoint, kNormal, AttenuationDistance::light);
    CHECK(t.distance == Approx(5.0));
    CHECK(t.attenuation == Approx(0.5));
    CHECK(t.n_dot_l == Approx(0.8));
    CHECK(t.specular_dot == Approx(0.8));
    CHECK(t.ambient.g == Approx(0.1));
    CHECK(t.diffuse.r == Approx(0.64));   // kd·Id·N·L = 1·0.8·0.8, before the attenuation
    CHECK(t.specular.r == Approx(0.32));  // ks·Is·(R·V)² = 1·0.5·0.64
    CHECK(t.contribution.r == Approx(0.58));  // 0.1 + (0.64 + 0.32) / 2
    CHECK(t.light_position == kLight.position);
}

TEST_CASE("lighting terms: fixed-function by hand", "[lighting][terms]") {
    // H = normalize(L + (0, 0, 1)) = normalize(0.6, 0, 1.8): N·H = 1.8 / sqrt(3.6) = 3 / sqrt(10).
    LightTerms t = fixed_function_light_terms(kMaterial, kLight, kPoint, kNormal);
    CHECK(t.specular_dot == Approx(3.0 / std::sqrt(10.0)));
    CHECK(t.specular.r == Approx(0.5 * 0.9));  // ks·Is·(N·H)² = 0.5·0.9
    CHECK(t.contribution.r == Approx(0.5 * (0.1 + 0.64 + 0.45)));  // att·(ambient + diffuse + specular)
}

TEST_CASE("lighting terms: base plus contributions clamped is shade for both models", "[lighting][terms]") {
    std::mt19937 rng(24);
    for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
        LightingModelSettings settings;
        settings.model = model;
        for (int k = 0; k < 500; ++k) {
            Material m{random_vec(rng, 0, 1), random_vec(rng, 0, 1), random_vec(rng, 0, 1), 1.0 + k % 60};
            std::vector<PointLight> lights;
            for (int i = 0; i < 1 + k % kMaxLights; ++i)
                lights.push_back({random_vec(rng, -20, 20), random_vec(rng, 0, 0.5), random_vec(rng, 0, 1),
                                  random_vec(rng, 0, 1), {1.0, 0.05, 0.001}});
            glm::dvec3 position = random_vec(rng, -5, 5) + glm::dvec3(0, 0, -15);
            glm::dvec3 normal = random_vec(rng, -1, 1);
            ShadeTerms terms = shade_terms(m, lights, settings, position, normal);
            glm::dvec3 sum = terms.base;
            for (const LightTerms& light : terms.lights) sum += light.contribution;
            REQUIRE(terms.lights.size() == lights.size());
            CHECK(glm::clamp(sum, 0.0, 1.0) == terms.colour);
            CHECK(terms.colour == shade(m, lights, settings, position, normal));
            CHECK(terms.base == (model == LightingModel::phong ? glm::dvec3(0.0) : m.ambient * settings.global_ambient));
        }
    }
}

TEST_CASE("lighting terms: a term view is the scaled sum of that term over the lights", "[lighting][terms]") {
    LightingModelSettings settings;
    std::vector<PointLight> lights{kLight, kLight};
    LightTerms t = phong_light_terms(kMaterial, kLight, kPoint, kNormal, AttenuationDistance::light);
    settings.term_scale = 0.5;
    settings.term = LightingTerm::diffuse;
    CHECK(shade(kMaterial, lights, settings, kPoint, kNormal).r == Approx(t.diffuse.r));
    settings.term = LightingTerm::attenuation;
    CHECK(shade(kMaterial, lights, settings, kPoint, kNormal) == glm::dvec3(t.attenuation));
    settings.term = LightingTerm::n_dot_l;
    CHECK(shade(kMaterial, lights, settings, kPoint, kNormal).g == Approx(0.8));
    settings.term = LightingTerm::specular;
    CHECK(shade(kMaterial, lights, settings, kPoint, kNormal).r == Approx(t.specular.r));
    settings.term = LightingTerm::ambient;
    settings.term_scale = 10.0;  // 2 × 0.1 × 10 = 2: clamped as the colour is
    CHECK(shade(kMaterial, lights, settings, kPoint, kNormal).g == 1.0);
}
