// The coefficients the formula holds beside the light colours, as the viewer's K and ± keys tune
// them: the material's k_a, k_d, k_s (per channel) and n, and the selected light's attenuation a, b,
// c and its orbit radius. Each step stays inside what the scene file allows (docs/scene-file.md),
// so that a saved scene always loads back.
#pragma once

#include <string>

#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// k_a.R, k_a.G, k_a.B, k_d.R … k_s.B, n, a, b, c, radius (named as the scene file names them).
inline constexpr int kCoefficientCount = 14;
inline constexpr int kShininessCoefficient = 9;
inline constexpr int kRadiusCoefficient = 13;

// The scene file's names: "material.diffuse.G", "material.shininess", "attenuation.constant",
// "orbit.radius".
std::string coefficient_name(int coefficient);

// A value one step up (steps = +1) or down (−1) with why it stopped short, if it did.
struct Step {
    double value;
    std::string clamp;  // empty, or "clamped: 1.00 is the top"
};

// Coefficient `coefficient` of `scene` (light `light` for a, b, c and the radius) one step on:
// k_a, k_d, k_s by tenths in [0, 1]; n along 0, 1, 2, 5, 10, 20, 50 … 10000 (at most 128 with the
// fixed-function model); a, b, c along 0, 10⁻⁶, 2·10⁻⁶, 5·10⁻⁶ … 10⁶, never all three 0; the radius
// by whole units, at most 10⁶ and never so small that the light's marker touches the object.
Step step_coefficient(const Scene& scene, int light, int coefficient, int steps);

// `wanted` for coefficient `coefficient` made what the scene file allows, as the steps keep it, with
// why it was changed where it was: the panel's value, which a slider or a typed number may take
// anywhere.
Step settled_coefficient(const Scene& scene, int light, int coefficient, double wanted);

// The value itself, for reading and writing (light `light` for a, b, c and the radius).
double& coefficient_value(Scene& scene, int light, int coefficient);

// One step on a 1-2-5 ladder (…, 0.1, 0.2, 0.5, 1, 2, 5, 10, …) from `lowest` to `highest`, both on
// it, with 0 below `lowest`: a value off the ladder goes to the next one in the pressed direction.
double step_one_two_five(double value, int steps, double lowest, double highest);

// The smallest orbit radius, in whole units, at which a light in the orbit's direction keeps its
// marker clear of the object.
double lowest_light_radius(const ObjectSettings& object, const Orbit& orbit);

// material  ambient (k_a) 1.00 1.00 1.00  diffuse (k_d) 0.80 0.80 0.80  specular (k_s) 1.00 1.00 1.00
//   shininess (n) 20  [material.shininess]   (one line)
std::string material_line(const Scene& scene, int selected);
// light 0  constant (a) 1  linear (b) 0.05  quadratic (c) 0.001  radius 10.00  [orbit.radius]
std::string attenuation_line(const Scene& scene, int light, int selected);

// A number as the console and the help show a, b, c and n: up to 4 significant digits, "0.001".
std::string short_number(double value);

}  // namespace phonglab::app
