#include "phonglab/app/viewer/inspection_change.h"

#include <algorithm>
#include <cstdio>

#include <glm/common.hpp>

#include "phonglab/core/render/inspection_report.h"

namespace phonglab::app {
namespace {

// The report's spellings (inspection_report.h), so that a change reads as the report it follows.
std::string number(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.4f", v);
    return text;
}

// One term as printed now and before; it changed where the printed text did.
struct Term {
    std::string name, formula, now, before;
};

// Per vertex a light's terms at the pixel are only what it adds, the weighted sum of the vertices'
// (pixel_inspection.h): its other fields are zero there, not terms that changed.
void add_light_terms(std::vector<Term>& terms, const std::string& light, const LightTerms& now,
                     const LightTerms& before, bool fixed_function, bool per_vertex) {
    if (per_vertex) {
        terms.push_back({light + " adds", "", vector_text(now.contribution), vector_text(before.contribution)});
        return;
    }
    const char* dot = fixed_function ? "N.H" : "R.V";
    terms.push_back({light + " ambient", " ka*Ia", vector_text(now.ambient), vector_text(before.ambient)});
    terms.push_back({light + " diffuse", " kd*Id*max(N.L, 0)", vector_text(now.diffuse), vector_text(before.diffuse)});
    terms.push_back({light + " specular", std::string(" ks*Is*max(") + dot + ", 0)^n", vector_text(now.specular),
                     vector_text(before.specular)});
    terms.push_back({light + " attenuation", "", number(now.attenuation), number(before.attenuation)});
    terms.push_back({light + " N.L", "", number(now.n_dot_l), number(before.n_dot_l)});
    terms.push_back({light + " " + dot, "", number(now.specular_dot), number(before.specular_dot)});
    terms.push_back({light + " adds", "", vector_text(now.contribution), vector_text(before.contribution)});
}

// "light 0 diffuse kd*Id*max(N.L, 0) (0.48, …), was (0.42, …); also light 0 adds": the first changed
// term in full, the others by name; empty where none changed.
std::string changed_terms(const Scene& scene, const PixelInspection& now, const PixelInspection& before) {
    std::vector<Term> terms{{"base", "", vector_text(now.terms.base), vector_text(before.terms.base)}};
    bool fixed_function = scene.lighting.model.model == LightingModel::fixed_function;
    bool per_vertex = now.per_vertex || before.per_vertex;
    std::size_t lights = std::min(now.terms.lights.size(), before.terms.lights.size());
    for (std::size_t l = 0; l < lights; ++l)
        add_light_terms(terms, "light " + std::to_string(l), now.terms.lights[l], before.terms.lights[l],
                        fixed_function, per_vertex);
    std::string line;
    for (const Term& term : terms) {
        if (term.now == term.before) continue;
        if (line.empty()) {
            line = "  " + term.name + term.formula + " " + term.now + ", was " + term.before;
            continue;
        }
        line += line.find("; also ") == std::string::npos ? "; also " : ", ";
        line += term.name;
    }
    return line;
}

}  // namespace

std::vector<std::string> inspection_change(const Scene& scene, const std::optional<PixelInspection>& before,
                                           const std::optional<PixelInspection>& now, int x, int row) {
    std::string pixel = "pixel " + std::to_string(x) + "," + std::to_string(row);
    if (!before && !now) return {};
    if (!now) return {pixel + " sees no object now (it was " + colour_in_bytes(before->terms.colour) + ")"};
    std::string colour = pixel + "  colour " + colour_in_bytes(now->terms.colour);
    if (!before) return {colour + ", was the background (I twice there prints the whole report)"};
    bool same = colour_in_bytes(now->terms.colour) == colour_in_bytes(before->terms.colour);
    colour += same ? ", unchanged" : ", was " + colour_in_bytes(before->terms.colour);
    std::string terms = changed_terms(scene, *now, *before);
    if (terms.empty()) return {colour};
    return {colour, terms};
}

void InspectedPixel::press_i(glm::ivec2 under_cursor) {
    if (pixel_ == under_cursor) {
        *this = InspectedPixel();
        return;
    }
    pixel_ = under_cursor;
    due_ = true;
    stale_ = false;
    whole_ = true;
}

void InspectedPixel::follow(bool scene_or_light_changed, bool dragging) {
    if (pixel_ && scene_or_light_changed) stale_ = true;
    if (stale_ && !dragging) {
        due_ = true;
        stale_ = false;
    }
}

std::string InspectedPixel::take(const Scene& scene, const std::optional<PixelInspection>& now,
                                 const std::string& report) {
    std::string text;
    if (whole_ || !pixel_)
        text = report;
    else
        for (const std::string& line : inspection_change(scene, last_, now, pixel_->x, pixel_->y)) text += line + "\n";
    due_ = false;
    whole_ = false;
    last_ = now;
    return text;
}

}  // namespace phonglab::app
