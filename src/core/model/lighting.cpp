// The two lighting models (docs/lab-tasks.md) in eye space (eye at the origin); shaders/lighting.glsl is the
// same code in GLSL, function for function, so that the two can be read side by side.
#include "phonglab/core/model/lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace phonglab {

glm::dvec3 safe_normalize(glm::dvec3 v) {
    // Divide by the largest component first: |v|² would underflow for tiny v and overflow for huge v.
    double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(largest > 0.0)) return glm::dvec3(0.0);
    v /= largest;
    return v / glm::length(v);
}

double attenuation_factor(const Attenuation& attenuation, double d) {
    double denominator = attenuation.constant + attenuation.linear * d + attenuation.quadratic * d * d;
    // Below the smallest normal double, 1 / denominator would overflow to infinity.
    return std::abs(denominator) >= std::numeric_limits<double>::min() ? 1.0 / denominator : 0.0;
}

double specular_power(double x, double n) {
    return n == 0.0 ? 1.0 : (x <= 0.0 ? 0.0 : std::pow(x, n));
}

LightTerms phong_light_terms(const Material& material, const PointLight& light, glm::dvec3 position,
                             glm::dvec3 normal, AttenuationDistance distance_to) {
    LightTerms t;
    t.light_position = light.position;
    glm::dvec3 light_dir = safe_normalize(light.position - position);  // zero when the light is at the point
    glm::dvec3 view_dir = safe_normalize(-position);
    t.distance = distance_to == AttenuationDistance::viewer ? glm::length(position)
                                                            : glm::length(light.position - position);
    t.attenuation = attenuation_factor(light.attenuation, t.distance);
    // ambient
    t.ambient = material.ambient * light.ambient;
    // diffuse
    t.n_dot_l = glm::dot(normal, light_dir);
    t.diffuse = material.diffuse * light.diffuse * std::max(t.n_dot_l, 0.0);
    // specular: s = 0 on the unlit side, tested before the power: shininess 0 (x⁰ = 1) stays dark there
    glm::dvec3 reflect_dir = 2.0 * t.n_dot_l * normal - light_dir;
    t.specular_dot = glm::dot(reflect_dir, view_dir);
    double spec = t.n_dot_l > 0.0 ? specular_power(t.specular_dot, material.shininess) : 0.0;
    t.specular = material.specular * light.specular * spec;
    t.contribution = t.ambient + (t.diffuse + t.specular) * t.attenuation;
    return t;
}

LightTerms fixed_function_light_terms(const Material& material, const PointLight& light, glm::dvec3 position,
                                      glm::dvec3 normal) {
    LightTerms t;
    t.light_position = light.position;
    glm::dvec3 light_dir = safe_normalize(light.position - position);
    glm::dvec3 halfway_dir = safe_normalize(light_dir + glm::dvec3(0.0, 0.0, 1.0));  // infinite viewer
    t.distance = glm::length(light.position - position);
    t.attenuation = attenuation_factor(light.attenuation, t.distance);
    // ambient
    t.ambient = material.ambient * light.ambient;
    // diffuse
    t.n_dot_l = glm::dot(normal, light_dir);
    t.diffuse = material.diffuse * light.diffuse * std::max(t.n_dot_l, 0.0);
    // specular: f = 0 on the unlit side, and no highlight where L + (0, 0, 1) = 0 leaves H undefined
    bool has_halfway = halfway_dir != glm::dvec3(0.0);
    t.specular_dot = glm::dot(normal, halfway_dir);
    double spec = t.n_dot_l > 0.0 && has_halfway ? specular_power(t.specular_dot, material.shininess) : 0.0;
    t.specular = material.specular * light.specular * spec;
    t.contribution = t.attenuation * (t.ambient + t.diffuse + t.specular);
    return t;
}

glm::dvec3 phong_light(const Material& material, const PointLight& light, glm::dvec3 position,
                       glm::dvec3 normal, AttenuationDistance distance_to) {
    return phong_light_terms(material, light, position, normal, distance_to).contribution;
}

glm::dvec3 fixed_function_light(const Material& material, const PointLight& light, glm::dvec3 position,
                                glm::dvec3 normal) {
    return fixed_function_light_terms(material, light, position, normal).contribution;
}

glm::dvec3 unlit_base(const Material& material, const LightingModelSettings& settings) {
    return settings.model == LightingModel::fixed_function ? material.ambient * settings.global_ambient
                                                           : glm::dvec3(0.0);
}

LightTerms light_terms(const Material& material, const PointLight& light, const LightingModelSettings& settings,
                       glm::dvec3 position, glm::dvec3 unit_normal) {
    return settings.model == LightingModel::fixed_function
               ? fixed_function_light_terms(material, light, position, unit_normal)
               : phong_light_terms(material, light, position, unit_normal, settings.attenuation_distance);
}

glm::dvec3 term_value(const LightTerms& terms, LightingTerm term) {
    switch (term) {
        case LightingTerm::ambient: return terms.ambient;
        case LightingTerm::diffuse: return terms.diffuse;
        case LightingTerm::specular: return terms.specular;
        case LightingTerm::attenuation: return glm::dvec3(terms.attenuation);
        case LightingTerm::n_dot_l: return glm::dvec3(std::max(terms.n_dot_l, 0.0));
        case LightingTerm::colour: break;
    }
    return terms.contribution;
}

glm::dvec3 shade(const Material& material, std::span<const PointLight> lights,
                 const LightingModelSettings& settings, glm::dvec3 position, glm::dvec3 normal) {
    glm::dvec3 unit_normal = safe_normalize(normal);  // interpolated normals are not unit; zero stays zero
    glm::dvec3 color = unlit_base(material, settings);
    glm::dvec3 view(0.0);  // the term view's sum
    for (const PointLight& light : lights) {
        LightTerms terms = light_terms(material, light, settings, position, unit_normal);
        color += terms.contribution;
        view += term_value(terms, settings.term);
    }
    return glm::clamp(settings.term == LightingTerm::colour ? color : view * settings.term_scale, 0.0, 1.0);
}

ShadeTerms shade_terms(const Material& material, std::span<const PointLight> lights,
                       const LightingModelSettings& settings, glm::dvec3 position, glm::dvec3 normal) {
    ShadeTerms terms;
    terms.unit_normal = safe_normalize(normal);  // as shade() renormalises it
    terms.base = unlit_base(material, settings);
    glm::dvec3 sum = terms.base;
    for (const PointLight& light : lights) {
        terms.lights.push_back(light_terms(material, light, settings, position, terms.unit_normal));
        sum += terms.lights.back().contribution;
    }
    terms.colour = glm::clamp(sum, 0.0, 1.0);
    return terms;
}

}  // namespace phonglab
