#include "app/viewer/coefficient_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/model/lines.h"

namespace phonglab::app {
namespace {

// The scene file's limits (docs/scene-file.md, scene_check.h): n in [0, 10000], at most 128 with the
// fixed-function model; a, b, c 0 or in [10⁻⁶, 10⁶]; the orbit radius in (0, 10⁶].
constexpr double kHighestShininess = 10000.0;
constexpr double kLowestAttenuation = 1e-6;
constexpr double kHighestAttenuation = 1e6;
constexpr double kHighestRadius = 1e6;
const char* const kAllZero = "clamped: constant, linear and quadratic cannot all be 0 (the light would be infinitely bright)";

// "[n]": built by appending, since "[" + name trips GCC 12's -Wrestrict (PR 105329).
std::string bracketed(const std::string& name) {
    return std::string("[").append(name).append("]");
}

std::string printed(const char* format, double value) {
    char text[48];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// m·10^e as the double nearest to it: 5/100 is the 0.05 a scene file reads, 5·0.01 need not be.
double ladder_value(int mantissa, int exponent) {
    return exponent >= 0 ? mantissa * std::pow(10.0, exponent) : mantissa / std::pow(10.0, -exponent);
}

double& attenuation_value(Attenuation& attenuation, int which) {
    double* values[] = {&attenuation.constant, &attenuation.linear, &attenuation.quadratic};
    return *values[which];
}

Step colour_step(double value, int steps) {
    double next = step_tenths(value, steps);
    if (next != value) return {next, ""};
    return {next, steps > 0 ? "clamped: 1.00 is the top" : "clamped: 0.00 is the bottom"};
}

Step shininess_step(const Scene& scene, double value, int steps) {
    double next = step_one_two_five(value, steps, 1.0, kHighestShininess);
    bool fixed = scene.lighting.model.model == LightingModel::fixed_function;
    if (fixed && next > kMaxFixedFunctionShininess)
        return {std::max(value, kMaxFixedFunctionShininess), "clamped: 128 is the fixed-function model's top"};
    if (next != value) return {next, ""};
    return {value, steps > 0 ? "clamped: 10000 is the top" : "clamped: 0 is the bottom"};
}

Step attenuation_step(const Attenuation& attenuation, int which, int steps) {
    Attenuation changed = attenuation;
    double& value = attenuation_value(changed, which);
    double before = value;
    value = step_one_two_five(before, steps, kLowestAttenuation, kHighestAttenuation);
    if (changed.constant == 0.0 && changed.linear == 0.0 && changed.quadratic == 0.0)
        return {before, kAllZero};
    if (value != before) return {value, ""};
    return {before, steps > 0 ? "clamped: 1e+06 is the top" : "clamped: 0 is the bottom"};
}

// Whole units, like the colours' tenths: a value off the grid goes to the next whole number.
Step radius_step(const Scene& scene, const Orbit& orbit, int steps) {
    constexpr double kSlack = 1e-9;
    double value = orbit.radius;
    double next = steps > 0 ? std::floor(value + kSlack) + 1.0 : std::ceil(value - kSlack) - 1.0;
    if (steps > 0) {
        if (value >= kHighestRadius) return {value, "clamped: 1000000 is the top"};
        return {std::min(next, kHighestRadius), ""};
    }
    double lowest = lowest_light_radius(scene.object, orbit);
    if (value <= lowest)
        return {value, "clamped: the marker would touch the " +
                           std::string(scene.object.shape == Shape::egg ? "egg" : "sphere") + " below radius " +
                           printed("%.0f", lowest)};
    return {std::max(next, lowest), ""};
}

}  // namespace

std::string coefficient_name(int coefficient) {
    // The scene file's names: the material's under "material", the light's under its own keys.
    static const char* const kNames[] = {"material.ambient.R",  "material.ambient.G",   "material.ambient.B",
                                         "material.diffuse.R",  "material.diffuse.G",   "material.diffuse.B",
                                         "material.specular.R", "material.specular.G",  "material.specular.B",
                                         "material.shininess",  "attenuation.constant", "attenuation.linear",
                                         "attenuation.quadratic", "orbit.radius"};
    return kNames[coefficient];
}

double& coefficient_value(Scene& scene, int light, int coefficient) {
    Material& material = scene.material;
    if (coefficient < kShininessCoefficient) {
        glm::dvec3* colours[] = {&material.ambient, &material.diffuse, &material.specular};
        return (*colours[coefficient / 3])[coefficient % 3];
    }
    if (coefficient == kShininessCoefficient) return material.shininess;
    SceneLight& selected = scene.lights.at(static_cast<std::size_t>(light));
    if (coefficient == kRadiusCoefficient) return selected.orbit.radius;
    return attenuation_value(selected.attenuation, coefficient - kShininessCoefficient - 1);
}

Step step_coefficient(const Scene& scene, int light, int coefficient, int steps) {
    Scene copy = scene;
    double value = coefficient_value(copy, light, coefficient);
    if (coefficient < kShininessCoefficient) return colour_step(value, steps);
    if (coefficient == kShininessCoefficient) return shininess_step(scene, value, steps);
    const SceneLight& selected = scene.lights.at(static_cast<std::size_t>(light));
    if (coefficient == kRadiusCoefficient) return radius_step(scene, selected.orbit, steps);
    return attenuation_step(selected.attenuation, coefficient - kShininessCoefficient - 1, steps);
}

namespace {

// 0 or [lowest, highest]: a value between 0 and lowest goes to the nearer of the two.
Step zero_or_within(double wanted, double lowest, double highest, const std::string& top) {
    if (wanted > highest) return {highest, "clamped: " + top + " is the top"};
    if (wanted <= 0.0) return {0.0, wanted < 0.0 ? "clamped: 0 is the bottom" : ""};
    if (wanted < lowest) return {wanted < lowest / 2 ? 0.0 : lowest, "clamped: 0 or at least 1e-06"};
    return {wanted, ""};
}

}  // namespace

Step settled_coefficient(const Scene& scene, int light, int coefficient, double wanted) {
    if (coefficient < kShininessCoefficient) {
        double value = std::clamp(wanted, 0.0, 1.0);
        if (value == wanted) return {value, ""};
        return {value, wanted > 1.0 ? "clamped: 1.00 is the top" : "clamped: 0.00 is the bottom"};
    }
    if (coefficient == kShininessCoefficient) {
        if (scene.lighting.model.model == LightingModel::fixed_function && wanted > kMaxFixedFunctionShininess)
            return {kMaxFixedFunctionShininess, "clamped: 128 is the fixed-function model's top"};
        return zero_or_within(wanted, kLowestAttenuation, kHighestShininess, "10000");
    }
    const SceneLight& selected = scene.lights.at(static_cast<std::size_t>(light));
    if (coefficient == kRadiusCoefficient) {
        double lowest = lowest_light_radius(scene.object, selected.orbit);
        if (wanted > kHighestRadius) return {kHighestRadius, "clamped: 1000000 is the top"};
        if (wanted < lowest)
            return {lowest, "clamped: the marker would touch the " +
                                std::string(scene.object.shape == Shape::egg ? "egg" : "sphere") + " below radius " +
                                printed("%.0f", lowest)};
        return {wanted, ""};
    }
    int which = coefficient - kShininessCoefficient - 1;
    Step step = zero_or_within(wanted, kLowestAttenuation, kHighestAttenuation, "1e+06");
    Attenuation changed = selected.attenuation;
    attenuation_value(changed, which) = step.value;
    if (changed.constant == 0.0 && changed.linear == 0.0 && changed.quadratic == 0.0) {
        Attenuation before = selected.attenuation;
        return {attenuation_value(before, which),
                kAllZero};
    }
    return step;
}

double step_one_two_five(double value, int steps, double lowest, double highest) {
    constexpr double kSlack = 1e-9;  // relative: a value read from a file as 0.05 is on the ladder
    std::vector<double> ladder{0.0};
    for (int exponent = -6; exponent <= 6; ++exponent)
        for (int mantissa : {1, 2, 5}) {
            double rung = ladder_value(mantissa, exponent);
            if (rung >= lowest * (1.0 - kSlack) && rung <= highest * (1.0 + kSlack)) ladder.push_back(rung);
        }
    if (steps > 0) {
        for (double rung : ladder)
            if (rung > value * (1.0 + kSlack)) return rung;
        return value;
    }
    for (auto rung = ladder.rbegin(); rung != ladder.rend(); ++rung)
        if (*rung < value * (1.0 - kSlack)) return *rung;
    return 0.0;
}

double lowest_light_radius(const ObjectSettings& object, const Orbit& orbit) {
    glm::dvec3 direction = glm::normalize(orbit_offset({1.0, orbit.theta_deg, orbit.phi_deg}));
    double radius = 1.0;
    while (radius < kHighestRadius && distance_to_object(object, radius * direction) <= kMarkerRadius)
        radius += 1.0;
    return radius;
}

std::string short_number(double value) {
    return printed("%.6g", value);
}

std::string material_line(const Scene& scene, int selected) {
    const Material& m = scene.material;
    auto group = [](const char* name, glm::dvec3 c) {
        return std::string(name) + " " + printed("%.2f", c.r) + " " + printed("%.2f", c.g) + " " +
               printed("%.2f", c.b) + "  ";
    };
    std::string tag = selected >= 0 && selected <= kShininessCoefficient ? bracketed(coefficient_name(selected)) : "";
    std::string line = "material  " + group("ambient (k_a)", m.ambient) + group("diffuse (k_d)", m.diffuse) +
                       group("specular (k_s)", m.specular) + "shininess (n) " + short_number(m.shininess);
    return tag.empty() ? line : line + "  " + tag;
}

std::string attenuation_line(const Scene& scene, int light, int selected) {
    const SceneLight& l = scene.lights.at(static_cast<std::size_t>(light));
    std::string tag = selected > kShininessCoefficient ? bracketed(coefficient_name(selected)) : "";
    std::string line = "light " + std::to_string(light) + "  constant (a) " + short_number(l.attenuation.constant) +
                       "  linear (b) " + short_number(l.attenuation.linear) + "  quadratic (c) " +
                       short_number(l.attenuation.quadratic) + "  radius " + printed("%.2f", l.orbit.radius);
    return tag.empty() ? line : line + "  " + tag;
}

}  // namespace phonglab::app
