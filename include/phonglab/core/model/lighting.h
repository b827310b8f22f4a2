// The lighting equations (docs/lab-tasks.md), once in C++: each function has a GLSL twin of the same name,
// in the same order, in shaders/lighting.glsl. Everything is in eye space: the eye is at the origin.
#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace phonglab {

struct Material {
    glm::dvec3 ambient{1.0};   // ka
    glm::dvec3 diffuse{1.0};   // kd
    glm::dvec3 specular{1.0};  // ks
    double shininess = 20.0;   // n

    bool operator==(const Material&) const = default;
};

struct Attenuation {
    double constant = 1.0;     // a
    double linear = 0.05;      // b
    double quadratic = 0.001;  // c

    bool operator==(const Attenuation&) const = default;
};

// One point light as the equations see it: its position in eye space and its three colours.
struct PointLight {
    glm::dvec3 position{0.0};
    glm::dvec3 ambient{0.0};   // Ia
    glm::dvec3 diffuse{0.0};   // Id
    glm::dvec3 specular{0.0};  // Is
    Attenuation attenuation;
};

enum class LightingModel { phong, fixed_function };
enum class AttenuationDistance { light, viewer };  // d: point to light (GL), or point to eye (the slide)

// What shade() returns: the equation's colour, or one of its terms alone (a term view), summed over
// the lights and multiplied by LightingModelSettings::term_scale: ka·Ia, kd·Id·max(N·L, 0), the
// specular term, the attenuation factor 1 / (a + b·d + c·d²), or max(N·L, 0), each before the
// attenuation, each clamped to [0, 1] as the colour is. A view, not part of the scene file.
enum class LightingTerm { colour, ambient, diffuse, specular, attenuation, n_dot_l };

struct LightingModelSettings {
    LightingModel model = LightingModel::phong;
    AttenuationDistance attenuation_distance = AttenuationDistance::light;
    glm::dvec3 global_ambient{0.2};  // Ga, used by the fixed-function model only
    LightingTerm term = LightingTerm::colour;
    double term_scale = 1.0;  // what a term view multiplies its sum by, so that it can be seen

    bool operator==(const LightingModelSettings&) const = default;
};

inline constexpr int kMaxLights = 8;
inline constexpr double kMaxFixedFunctionShininess = 128.0;  // GL's limit for GL_SHININESS

// v / |v|, or the zero vector for the zero vector (GLSL's normalize is undefined there).
glm::dvec3 safe_normalize(glm::dvec3 v);

// 1 / (a + b·d + c·d²); 0 where the denominator is 0 (a light with no constant term, at d = 0),
// or so close to 0 that its inverse would overflow.
double attenuation_factor(const Attenuation& attenuation, double d);

// max(x, 0)ⁿ with 0⁰ = 1, never calling pow(0, 0).
double specular_power(double x, double n);

// One light's terms at a point, each as the equation writes it before the attenuation: what the light
// adds there is `contribution`, attenuation included. The *_light_terms functions compute them; the
// *_light functions and shade() add up nothing else, so the equation is written once.
struct LightTerms {
    glm::dvec3 light_position{0.0};  // eye space
    double distance = 0.0;           // d
    double attenuation = 0.0;        // 1 / (a + b·d + c·d²)
    double n_dot_l = 0.0;            // N·L
    double specular_dot = 0.0;       // R·V (phong) or N·H (fixed-function), before max(·, 0)ⁿ
    glm::dvec3 ambient{0.0};         // ka·Ia
    glm::dvec3 diffuse{0.0};         // kd·Id·max(N·L, 0)
    glm::dvec3 specular{0.0};        // s·ks·Is·max(R·V, 0)ⁿ, or f·ks·Is·max(N·H, 0)ⁿ
    glm::dvec3 contribution{0.0};    // phong: ambient + (diffuse + specular)·att; fixed: att·(sum of the three)
};

// The terms of phong_light and fixed_function_light below.
LightTerms phong_light_terms(const Material& material, const PointLight& light, glm::dvec3 position,
                             glm::dvec3 normal, AttenuationDistance distance);
LightTerms fixed_function_light_terms(const Material& material, const PointLight& light, glm::dvec3 position,
                                      glm::dvec3 normal);

// One light's share of the seed's Phong equation at a point with unit normal `normal`:
// ka·Ia + (kd·Id·max(N·L, 0) + s·ks·Is·max(R·V, 0)ⁿ) / (a + b·d + c·d²), not clamped.
glm::dvec3 phong_light(const Material& material, const PointLight& light, glm::dvec3 position,
                       glm::dvec3 normal, AttenuationDistance distance);

// One light's share of OpenGL 2.1 §2.14.1 (infinite viewer, no spot, no emission), not clamped:
// att·[ka·Ia + max(N·L, 0)·kd·Id + f·max(N·H, 0)ⁿ·ks·Is].
glm::dvec3 fixed_function_light(const Material& material, const PointLight& light, glm::dvec3 position,
                                glm::dvec3 normal);

// What no light adds: ka·Ga for the fixed-function model, zero for phong.
glm::dvec3 unlit_base(const Material& material, const LightingModelSettings& settings);

// One light's terms in the settings' model, at a unit normal.
LightTerms light_terms(const Material& material, const PointLight& light, const LightingModelSettings& settings,
                       glm::dvec3 position, glm::dvec3 unit_normal);

// One light's share of a term view: the term `term` names (its contribution for the colour).
glm::dvec3 term_value(const LightTerms& terms, LightingTerm term);

// The colour of a point: the sum over the lights (plus ka·Ga for fixed-function), each channel
// clamped to [0, 1]; or the term view settings.term asks for. `normal` is renormalised here
// (safe_normalize), as the fragment shader does.
glm::dvec3 shade(const Material& material, std::span<const PointLight> lights,
                 const LightingModelSettings& settings, glm::dvec3 position, glm::dvec3 normal);

// Everything shade() adds up at a point: the base, each light's terms, and their clamped sum, which
// is shade()'s colour bit for bit (the same sum in the same order) where settings.term is the colour.
struct ShadeTerms {
    glm::dvec3 unit_normal{0.0};  // the normal the equation used: `normal` renormalised
    glm::dvec3 base{0.0};
    std::vector<LightTerms> lights;
    glm::dvec3 colour{0.0};  // clamp(base + Σ contribution, 0, 1)
};
ShadeTerms shade_terms(const Material& material, std::span<const PointLight> lights,
                       const LightingModelSettings& settings, glm::dvec3 position, glm::dvec3 normal);

}  // namespace phonglab
