#include "app/viewer/pointer_events.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "app/viewer/controller_support.h"
#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/model/orbit.h"
#include "phonglab/core/scene/camera_clearance.h"

namespace phonglab::app {
namespace {

WindowView window_view(const ViewerState& s) {
    return {s.scene.camera, {s.window_width, s.window_height}};
}

// The dragged light's live line, each time θ or φ has gone kLiveStepDeg from the last one said.
void say_live(Update& u, const Orbit& now) {
    Orbit& said = u.state.said_orbit;
    if (std::abs(wrap_degrees(now.theta_deg - said.theta_deg)) < kLiveStepDeg &&
        std::abs(now.phi_deg - said.phi_deg) < kLiveStepDeg)
        return;
    said = now;
    say(u, "light " + std::to_string(u.state.light) + " moving: theta " + fixed1(now.theta_deg) + " phi " +
               fixed1(now.phi_deg));
}

// A dragged orbit with its angles rounded to 1e-9°: sums of dx·pix2angle (360/800 = 0.45 has no
// exact double) drift by an ulp a step, and a saved scene would read theta_deg −6.999999999999998
// where the console said −7.0. A billionth of a degree moves a light 2e-10 of its radius.
Orbit tidied(Orbit moved) {
    auto tidy = [](double degrees) { return wrap_degrees(std::round(degrees * 1e9) / 1e9); };  // 180 → −180
    moved.theta_deg = tidy(moved.theta_deg);
    moved.phi_deg = tidy(moved.phi_deg);
    return moved;
}

}  // namespace

void on_button(Update& u, const ButtonEvent& e) {
    ViewerState& s = u.state;
    Drag drag = e.button == MouseButton::left ? Drag::light : Drag::camera;
    if (e.pressed) {
        if (s.drag != Drag::none) return;  // one drag at a time: the first button keeps it
        s.drag = drag;
        s.cursor = e.cursor;
        if (const SceneLight* light = selected_light(s); light && drag == Drag::light) {
            s.grab = grab_light(window_view(s), light->orbit, e.cursor);
            s.said_orbit = light->orbit;
        }
        return;
    }
    if (s.drag != drag) return;
    s.drag = Drag::none;
    if (drag == Drag::camera) return say(u, camera_line(s));
    if (const SceneLight* light = selected_light(s))
        say(u, "light " + std::to_string(s.light) + " at theta " + fixed1(light->orbit.theta_deg) + " phi " +
                   fixed1(light->orbit.phi_deg));
}

void on_cursor(Update& u, const CursorEvent& e) {
    ViewerState& s = u.state;
    glm::dvec2 delta = e.cursor - s.cursor;
    s.cursor = e.cursor;
    double pix2angle = pix2angle_deg(s.window_width);
    if (s.drag == Drag::light) {
        if (SceneLight* light = selected_light(s)) {
            light->orbit = tidied(light_under_cursor(window_view(s), light->orbit, s.grab, e.cursor));
            say_live(u, light->orbit);
        }
    } else if (s.drag == Drag::camera) {
        double sense = camera_drag_sense(s.camera);
        s.camera = tidied(orbit_dragged(s.camera, sense * delta.x, delta.y, pix2angle));
        s.scene.camera = orbit_camera(s.scene.camera, s.camera);
    }
}

// Only the wheel's own axis moves the camera: sideways scrolling is bound to nothing and says nothing.
// At a limit the notch that reached it says so, and the notches after it stay quiet.
void on_scroll(Update& u, const ScrollEvent& e) {
    ViewerState& s = u.state;
    if (e.dy == 0.0) return;
    double before = s.camera.radius;
    s.camera.radius = allowed_camera_distance(s, s.camera.radius * std::pow(kScrollFactor, e.dy));
    if (s.camera.radius == before) return;
    s.scene.camera = orbit_camera(s.scene.camera, s.camera);
    bool at_limit = s.camera.radius != before * std::pow(kScrollFactor, e.dy);
    say(u, "camera distance " + fixed2(s.camera.radius) + (at_limit ? " (the limit)" : ""));
}

double allowed_camera_distance(const ViewerState& s, double wanted) {
    double aspect = s.window_height > 0 ? static_cast<double>(s.window_width) / s.window_height : 1.0;
    double closest =
        std::max(kMinCameraDistance, closest_camera_distance(s.scene, s.scene.camera.target,
                                                             glm::normalize(orbit_offset(s.camera)), aspect));
    double lowest = std::min(closest, s.camera.radius);  // a camera already closer is not pushed out
    return std::clamp(wanted, lowest, std::max(closest, kMaxCameraDistance));
}

std::string camera_line(const ViewerState& s) {
    return "camera at theta " + fixed1(s.camera.theta_deg) + " phi " + fixed1(s.camera.phi_deg) + " distance " +
           fixed2(s.camera.radius);
}

}  // namespace phonglab::app
