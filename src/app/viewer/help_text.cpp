// The H overlay's text (controller.h): the status block, always shown, and the key lists.
#include <cstdio>

#include "app/viewer/coefficient_keys.h"
#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

std::string printed(const char* format, double value) {
    char text[32];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// A value as the status shows it, in brackets where it is what the ± keys change.
std::string marked(const std::string& value, bool selected) {
    return selected ? " [" + value + "]" : "  " + value + " ";
}

// A single value, bracketed where selected: "radius [10.00]".
std::string tagged(const std::string& value, bool selected) {
    return selected ? "[" + value + "]" : value;
}

bool coefficient_selected(const ViewerState& s, int coefficient) {
    return s.tuning_coefficient && s.coefficient == coefficient;
}

// The material's k_a, k_d and k_s a line each, n after k_a.
void material_lines(const ViewerState& s, std::vector<std::string>& lines) {
    const char* names[] = {"k_a", "k_d", "k_s"};
    const glm::dvec3* colours[] = {&s.scene.material.ambient, &s.scene.material.diffuse,
                                   &s.scene.material.specular};
    for (int colour = 0; colour < 3; ++colour) {
        std::string line = std::string("material ") + names[colour];
        for (int channel = 0; channel < 3; ++channel)
            line += marked(printed("%.2f", (*colours[colour])[channel]),
                           coefficient_selected(s, colour * 3 + channel));
        if (colour == 0)
            line += "  n " + tagged(short_number(s.scene.material.shininess),
                                    coefficient_selected(s, kShininessCoefficient));
        lines.push_back(line);
    }
}

// The selected light and its colours, one per line, the selected value in brackets; after K, its
// attenuation instead of the colours (the window has room for the one block or the other).
void light_lines(const ViewerState& s, std::vector<std::string>& lines) {
    if (s.scene.lights.empty()) {
        std::string hint = no_lights_hint(s);
        std::size_t line_break = hint.find('\n');
        lines.push_back(hint.substr(0, line_break));
        lines.push_back(hint.substr(line_break + 1));
        return;
    }
    const SceneLight& light = s.scene.lights[static_cast<std::size_t>(s.light)];
    std::string which = "light " + std::to_string(s.light) + " of " + std::to_string(s.scene.lights.size());
    const Attenuation& fade = light.attenuation;
    // After K the first line gives the light's a, b, c (the selection is bracketed), so that the
    // status keeps its length: the material's three lines take the colours' place.
    lines.push_back(s.tuning_coefficient
                        ? which + "  a " + tagged(short_number(fade.constant), coefficient_selected(s, 10)) +
                              "  b " + tagged(short_number(fade.linear), coefficient_selected(s, 11)) + "  c " +
                              tagged(short_number(fade.quadratic), coefficient_selected(s, 12))
                        : which + ", " + selection_name(s) + " selected");
    lines.push_back("theta " + printed("%.1f", light.orbit.theta_deg) + "  phi " +
                    printed("%.1f", light.orbit.phi_deg) + "  radius " +
                    tagged(printed("%.2f", light.orbit.radius), coefficient_selected(s, kRadiusCoefficient)) +
                    (on_outline(s.scene.camera, light.orbit)    ? "  on the outline"
                     : on_far_side(s.scene.camera, light.orbit) ? "  far side"
                                                                : ""));
    if (s.tuning_coefficient) return;  // the material follows (material_lines)
    const char* names[] = {"ambient ", "diffuse ", "specular"};
    const glm::dvec3* colours[] = {&light.ambient, &light.diffuse, &light.specular};
    for (int colour = 0; colour < 3; ++colour) {
        std::string line = names[colour];
        for (int channel = 0; channel < 3; ++channel) {
            std::string value = printed("%.2f", (*colours[colour])[channel]);
            line += marked(value, !s.tuning_coefficient && s.component == colour * 3 + channel);
        }
        lines.push_back(line);
    }
}

// The object with its own settings: the egg's N as drawn and its normals, or the sphere's
// gluSphere parameters (the egg's settings do not apply to it).
std::string object_line(const ObjectSettings& object, int drawn_n) {
    if (object.shape == Shape::sphere)
        return "sphere  r " + printed("%.2f", object.radius) + "  slices " + std::to_string(object.slices) +
               "  stacks " + std::to_string(object.stacks);
    bool automatic = object.tessellation == kAutoTessellation;
    int n = automatic ? drawn_n : object.tessellation;
    std::string tessellation = n > 0 ? "N = " + std::to_string(n) : std::string("N not drawn yet");
    return "egg  " + tessellation + (automatic ? " (auto)" : "") + "  normals " +
           (object.normals == NormalMode::fixed ? "fixed" : "raw");
}

}  // namespace

std::string no_lights_hint(const ViewerState& s) {
    if (!s.scene.lights.empty()) return "";
    return s.scene.lighting.model.model == LightingModel::phong
               ? "no lights: the object gets no light\nand stays black (the scene file adds them)"
               : "no lights: only the global ambient\nlights the object (the scene file adds them)";
}

HelpText help_text(const ViewerState& s, const FrameFacts& facts) {
    HelpText help;
    light_lines(s, help.status);
    if (s.tuning_coefficient) material_lines(s, help.status);
    const Scene& scene = s.scene;
    help.status.push_back(object_line(scene.object, facts.drawn_tessellation));
    help.status.push_back(
        (s.ray_cast ? std::string("ray-cast (no mesh)") : std::string("shading ") + shading_rate_name(scene.lighting.shading)) +
        "  model " + (scene.lighting.model.model == LightingModel::phong ? "phong" : "fixed-function") +
        "  samples " + std::to_string(scene.samples));
    if (scene.lighting.model.term != LightingTerm::colour)
        help.status.push_back("term view: " + term_description(scene));

    help.keys = key_lines(false);
    for (const char* mouse :
         {"left drag  move the light", "right drag  orbit the camera", "scroll  camera distance"})
        help.keys.push_back(mouse);
    // A few brief keys to a line, each line at most about as wide as the status block's widest.
    std::vector<std::string> brief = key_lines(true);
    brief.insert(brief.end(), {"left drag light", "right drag camera", "scroll distance"});
    std::string line;
    for (const std::string& key : brief) {
        if (!line.empty() && line.size() + 2 + key.size() > 30) {
            help.short_keys.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : "  ") + key;
    }
    if (!line.empty()) help.short_keys.push_back(line);
    return help;
}

}  // namespace phonglab::app
