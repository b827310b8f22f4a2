#include "phonglab/core/scene/term_view.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <utility>

namespace phonglab {
namespace {

constexpr std::array<std::pair<LightingTerm, const char*>, 6> kNames{{{LightingTerm::colour, "colour"},
                                                                     {LightingTerm::ambient, "ambient"},
                                                                     {LightingTerm::diffuse, "diffuse"},
                                                                     {LightingTerm::specular, "specular"},
                                                                     {LightingTerm::attenuation, "attenuation"},
                                                                     {LightingTerm::n_dot_l, "n-dot-l"}}};

const char* formula(LightingTerm term, LightingModel model) {
    switch (term) {
        case LightingTerm::ambient: return "ka*Ia";
        case LightingTerm::diffuse: return "kd*Id*max(N.L, 0)";
        case LightingTerm::specular:
            return model == LightingModel::phong ? "ks*Is*max(R.V, 0)^n" : "ks*Is*max(N.H, 0)^n";
        case LightingTerm::attenuation: return "1/(a + b*d + c*d^2)";
        case LightingTerm::n_dot_l: return "max(N.L, 0)";
        case LightingTerm::colour: break;
    }
    return "the whole equation";
}

}  // namespace

std::string term_name(LightingTerm term) {
    for (auto [t, name] : kNames)
        if (t == term) return name;
    return "colour";
}

std::optional<LightingTerm> parse_term(std::string_view name) {
    for (auto [t, n] : kNames)
        if (name == n) return t;
    return std::nullopt;
}

double default_term_scale(const Scene& scene, LightingTerm term) {
    const double count = static_cast<double>(scene.lights.size());
    if ((term == LightingTerm::attenuation || term == LightingTerm::n_dot_l) && count > 0) return 1.0 / count;
    if (term != LightingTerm::ambient) return 1.0;
    glm::dvec3 sum(0.0);
    for (const SceneLight& light : scene.lights) sum += scene.material.ambient * light.ambient;
    double brightest = std::max({sum.r, sum.g, sum.b});
    return brightest > 0.0 ? 1.0 / brightest : 1.0;
}

Scene with_term_view(Scene scene, LightingTerm term) {
    scene.lighting.model.term = term;
    scene.lighting.model.term_scale = default_term_scale(scene, term);
    return scene;
}

std::string term_description(const Scene& scene) {
    const LightingModelSettings& settings = scene.lighting.model;
    if (settings.term == LightingTerm::colour) return "the colour: the whole equation";
    char text[200];
    std::snprintf(text, sizeof text, "%s alone: the sum over the %zu lights of %s, x %.4g",
                  term_name(settings.term).c_str(), scene.lights.size(), formula(settings.term, settings.model),
                  settings.term_scale);
    return text;
}

std::optional<TermGreyScale> term_grey_scale(const Scene& scene) {
    const LightingModelSettings& settings = scene.lighting.model;
    if ((settings.term != LightingTerm::attenuation && settings.term != LightingTerm::n_dot_l) ||
        scene.lights.empty() || !(settings.term_scale > 0.0))
        return std::nullopt;
    const double per_grey = 1.0 / (settings.term_scale * static_cast<double>(scene.lights.size()));
    return TermGreyScale{formula(settings.term, settings.model), 0.0, 0.5 * per_grey, per_grey};
}

}  // namespace phonglab
