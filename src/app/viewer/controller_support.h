// What the controller's handlers share, the keys' (controller.cpp) and the pointer's
// (pointer_events.cpp): a console line said, numbers as the console writes them, the selected light.
#pragma once

#include <cstdio>
#include <string>
#include <utility>

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

inline void say(Update& u, std::string line) {
    u.lines.push_back(std::move(line));
}

inline std::string fixed2(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}

inline std::string fixed1(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

// Null when the scene has no lights.
inline SceneLight* selected_light(ViewerState& s) {
    return s.light < static_cast<int>(s.scene.lights.size()) ? &s.scene.lights[s.light] : nullptr;
}

}  // namespace phonglab::app
