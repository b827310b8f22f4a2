// Term views: one term of the lighting equation drawn alone, scaled to be seen (render --term, the
// viewer's term key). shade() draws them (LightingModelSettings::term); this names them and picks
// their scale.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "phonglab/core/model/lighting.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// "colour", "ambient", "diffuse", "specular", "attenuation", "n-dot-l".
std::string term_name(LightingTerm term);
std::optional<LightingTerm> parse_term(std::string_view name);

// The scale a term view is drawn at: ambient's brightest channel of Σ ka·Ia at 1 (it is the same at
// every point); the attenuation and N·L as the mean over the lights; diffuse, specular and the colour
// as they are (1).
double default_term_scale(const Scene& scene, LightingTerm term);

// The scene drawing `term` alone at its default scale (the colour: the scene as it was).
Scene with_term_view(Scene scene, LightingTerm term);

// What a term view shows, e.g. "diffuse alone: the sum over the 2 lights of kd*Id*max(N.L, 0), x 1".
std::string term_description(const Scene& scene);

// What grey means in the views of a factor (the attenuation, N·L): a pixel's grey g in [0, 1] is the
// factor summed over the lights, times term_scale, clamped at 1; said per light (the lights' mean),
// the factor at g is g / (term_scale · lights). None for the other views and without lights.
struct TermGreyScale {
    std::string factor;         // "1/(a + b*d + c*d^2)", "max(N.L, 0)"
    double low, middle, high;   // the lights' mean of the factor at grey 0, 1/2 and 1
};
std::optional<TermGreyScale> term_grey_scale(const Scene& scene);

}  // namespace phonglab
