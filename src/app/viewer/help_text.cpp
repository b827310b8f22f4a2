// The H overlay's text (controller.h): the status block, always shown, and the key lists.
#include <cstdio>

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

// The selected light and its colours, one per line, the selected value in brackets.
void light_lines(const ViewerState& s, std::vector<std::string>& lines) {
    if (s.scene.lights.empty()) {
        std::string hint = no_lights_hint(s);
        std::size_t line_break = hint.find('\n');
        lines.push_back(hint.substr(0, line_break));
        lines.push_back(hint.substr(line_break + 1));
        return;
    }
    const SceneLight& light = s.scene.lights[static_cast<std::size_t>(s.light)];
    lines.push_back("light " + std::to_string(s.light) + " of " + std::to_string(s.scene.lights.size()) +
                    ", " + component_name(s.component) + " selected");
    lines.push_back("theta " + printed("%.1f", light.orbit.theta_deg) + "  phi " +
                    printed("%.1f", light.orbit.phi_deg) + "  radius " + printed("%.2f", light.orbit.radius) +
                    (on_far_side(s.scene.camera, light.orbit) ? "  far side" : ""));
    const char* names[] = {"ambient ", "diffuse ", "specular"};
    const glm::dvec3* colours[] = {&light.ambient, &light.diffuse, &light.specular};
    for (int colour = 0; colour < 3; ++colour) {
        std::string line = names[colour];
        for (int channel = 0; channel < 3; ++channel) {
            std::string value = printed("%.2f", (*colours[colour])[channel]);
            line += s.component == colour * 3 + channel ? " [" + value + "]" : "  " + value + " ";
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
    const Scene& scene = s.scene;
    help.status.push_back(object_line(scene.object, facts.drawn_tessellation));
    help.status.push_back(
        std::string("shading ") + (scene.lighting.shading == ShadingRate::fragment ? "fragment" : "vertex") +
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
