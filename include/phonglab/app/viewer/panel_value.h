// One value of the viewer's panel, as the desktop's Dear ImGui panel and the page's controls both
// show it: the scene file's name and JSON pointer, how it is edited and within what, and whether
// the scene file left it out (panel_model.h lists them for a viewer's state).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace phonglab::app {

enum class PanelControl {
    colour,        // R, G, B in [0, 1]
    slider,        // a number in [low, high]
    choice,        // one of `choices`, by index
    toggle,        // on (1) or off (0)
    tessellation,  // "auto" (0) or N in [low, high]; value.y is the N drawn
};

struct PanelValue {
    // The scene file's JSON pointer ("/lights/0/diffuse", "/material/shininess"), or for what the file
    // does not keep, "viewer/" and a name ("viewer/ray_cast", "viewer/camera/theta_deg").
    std::string id;
    std::string label;  // the scene file's name, with the lecture's symbol where it has one: "shininess (n)"
    std::string group;  // the heading it is listed under: "light 0", "material", "object", …
    PanelControl control = PanelControl::slider;
    glm::dvec3 value{0.0};  // a colour's R, G, B; otherwise value.x (a choice's index, a toggle's 0 or 1)
    double low = 0.0;       // a slider's ends; values beyond them are the controller's to refuse
    double high = 1.0;
    bool logarithmic = false;          // a, b, c, n and the radii span decades
    bool whole = false;                // a slider of whole numbers (the sphere's slices and stacks)
    std::vector<std::string> choices;  // a choice's words, the scene file's where it has them
    bool filled_in = false;            // the scene file left it out and the viewer took the default

    bool operator==(const PanelValue&) const = default;
};

}  // namespace phonglab::app
