// The left drag from the camera's point of view: the light goes where the mouse points on its orbit
// sphere, so that its marker stays under the cursor from any camera (docs/viewer.md).
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>
#include "catch_compat.h"

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/core/render/frame.h"

namespace phonglab::app {
namespace {

constexpr double kPixelTolerance = 0.01;  // a hundredth of a pixel

Camera looking_from(glm::dvec3 eye, glm::dvec3 up) {
    Camera camera;
    camera.eye = eye;
    camera.up = up;
    return camera;
}

// The marker's centre in window pixels (y down), as the renderer draws it: its own projection.
glm::dvec2 drawn_at(const WindowView& view, const Orbit& light) {
    Scene scene;
    scene.camera = view.camera;
    FrameSetup frame = frame_setup(scene, view.size.x, view.size.y);
    glm::dvec4 clip = frame.projection * frame.view * glm::dvec4(orbit_offset(light), 1.0);
    glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x + 1.0) / 2.0 * view.size.x, (1.0 - ndc.y) / 2.0 * view.size.y};
}

// Pressed on the marker, then moved to `cursor`.
Orbit dragged_to(const WindowView& view, const Orbit& light, glm::dvec2 cursor) {
    glm::dvec2 marker = drawn_at(view, light);
    return light_under_cursor(view, light, grab_light(view, light, marker), cursor);
}

struct View {
    const char* name;
    WindowView view;
    Orbit light;
};

const View kViews[] = {
    {"default camera", {looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {800, 800}}, {10.0, 60.0, 20.0}},
    {"above the pole", {looking_from({0.0, 20.0, 0.0}, {0.0, 0.0, -1.0}), {800, 800}}, {10.0, 60.0, 70.0}},
    {"upside down", {looking_from({0.0, 0.0, 20.0}, {0.0, -1.0, 0.0}), {800, 800}}, {10.0, 60.0, 20.0}},
    {"far side, from the front",
     {looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {800, 800}},
     {10.0, -60.0, 20.0}},
    {"oblique, wide window",
     {looking_from({12.0, -9.0, 14.0}, {0.0, 1.0, 0.0}), {1280, 600}},
     {8.0, 40.0, -20.0}},
    {"inside the orbit", {looking_from({0.0, 2.0, 6.0}, {0.0, 1.0, 0.0}), {640, 480}}, {10.0, -80.0, 10.0}},
};

}  // namespace

TEST_CASE("the marker stays under the cursor up and down and sideways from several cameras", "[drag]") {
    const glm::dvec2 steps[] = {{40.0, 0.0}, {-40.0, 0.0}, {0.0, -40.0}, {0.0, 40.0}, {25.0, -30.0}};
    for (const View& v : kViews)
        for (glm::dvec2 step : steps) {
            glm::dvec2 cursor = drawn_at(v.view, v.light) + step;
            Orbit moved = dragged_to(v.view, v.light, cursor);
            glm::dvec2 marker = drawn_at(v.view, moved);
            INFO(v.name << ": cursor (" << cursor.x << ", " << cursor.y << "), marker (" << marker.x << ", "
                        << marker.y << ")");
            CHECK(glm::length(marker - cursor) < kPixelTolerance);
            CHECK(on_far_side(v.view.camera, moved) == on_far_side(v.view.camera, v.light));
            CHECK(moved.radius == v.light.radius);
        }
}

TEST_CASE("a press beside the marker moves it by the cursor's motion without a jump", "[drag]") {
    const View& v = kViews[0];
    glm::dvec2 press = drawn_at(v.view, v.light) + glm::dvec2(30.0, -12.0);
    LightGrab grab = grab_light(v.view, v.light, press);
    CHECK(glm::length(grab.offset - glm::dvec2(-30.0, 12.0)) < 1e-9);
    Orbit unmoved = light_under_cursor(v.view, v.light, grab, press);
    CHECK(glm::length(orbit_offset(unmoved) - orbit_offset(v.light)) < 1e-9);
    Orbit moved = light_under_cursor(v.view, v.light, grab, press + glm::dvec2(-50.0, 35.0));
    CHECK(glm::length(drawn_at(v.view, moved) - (drawn_at(v.view, v.light) + glm::dvec2(-50.0, 35.0))) <
          kPixelTolerance);
}

TEST_CASE("past the orbit's outline the light stays on it in the cursor's direction", "[drag]") {
    for (const View& v : kViews) {
        if (glm::length(v.view.camera.eye) <= v.light.radius) continue;  // no outline from inside
        glm::dvec2 centre = drawn_at(v.view, Orbit{1e-9, 0.0, 0.0});     // where the orbit's centre appears
        for (glm::dvec2 far_away :
             {glm::dvec2(-5000.0, 0.0), glm::dvec2(100.0, -4000.0), glm::dvec2(3000.0, 3000.0)}) {
            Orbit moved = dragged_to(v.view, v.light, centre + far_away);
            glm::dvec3 at = orbit_offset(moved);
            INFO(v.name << ": towards (" << far_away.x << ", " << far_away.y << ")");
            // On the outline: the line of sight touches the sphere there (it is perpendicular to the radius).
            CHECK(glm::dot(at, at - v.view.camera.eye) == Approx(0.0).margin(1e-9 * glm::dot(at, at)));
            glm::dvec2 seen = drawn_at(v.view, moved) - centre;
            CHECK(std::abs(seen.x * far_away.y - seen.y * far_away.x) <
                  1e-6 * glm::length(far_away) * glm::length(seen));
            CHECK(glm::dot(seen, far_away) > 0.0);
        }
    }
}

TEST_CASE("over a seeded sweep of cameras lights and cursors the marker lands under the cursor", "[drag]") {
    std::mt19937 random(1212);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int checked = 0, far_side = 0;
    double worst = 0.0;
    while (checked < 2000) {
        Orbit eye_orbit{5.0 + 30.0 * (unit(random) + 1.0), 180.0 * unit(random), 89.0 * unit(random)};
        WindowView view{orbit_camera(Camera{}, eye_orbit), {800, 600}};
        Orbit light{10.0, 180.0 * unit(random), 90.0 * unit(random)};
        std::optional<glm::dvec2> marker = light_on_window(view, light);
        if (!marker) continue;  // behind the eye
        glm::dvec2 cursor = *marker + 60.0 * glm::dvec2(unit(random), unit(random));
        Orbit moved = dragged_to(view, light, cursor);
        // Only where the cursor's ray meets the sphere on the light's hemisphere: elsewhere it is the rim.
        if (on_far_side(view.camera, moved) != on_far_side(view.camera, light)) continue;
        if (std::abs(glm::dot(orbit_offset(moved), view.camera.eye) - 100.0) < 1e-6) continue;
        ++checked;
        far_side += on_far_side(view.camera, light) ? 1 : 0;
        double miss = glm::length(drawn_at(view, moved) - cursor);
        worst = std::max(worst, miss);
        INFO("camera " << eye_orbit.radius << " " << eye_orbit.theta_deg << " " << eye_orbit.phi_deg
                       << ", light " << light.theta_deg << " " << light.phi_deg);
        REQUIRE(miss < kPixelTolerance);
    }
    CHECK(far_side > 200);  // both hemispheres were tried
    WARN("worst distance between the cursor and the marker: " << worst << " px over " << checked << " drags");
}

TEST_CASE("a drag past the outline leaves the light on the outline, which the help says, not the far side",
          "[drag]") {
    WindowView view{looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {800, 800}};
    for (double theta : {60.0, 100.0, 150.0}) {
        Orbit light{10.0, theta, 20.0};
        CAPTURE(theta);
        REQUIRE_FALSE(on_outline(view.camera, light));
        Orbit moved = dragged_to(view, light, drawn_at(view, light) + glm::dvec2(900.0, 40.0));  // far past the rim
        CHECK(on_outline(view.camera, moved));
        ViewerState s = initial_state(default_scene(), 800);
        s.scene.camera = view.camera;
        s.scene.lights[0].orbit = moved;
        std::string orbit_line = help_text(s, {42}).status[1];
        CHECK(orbit_line.ends_with("  on the outline"));
        CHECK(orbit_line.find("far side") == std::string::npos);
    }
}

TEST_CASE("a drag keeps the radius and writes φ between −90° and 90°", "[drag]") {
    WindowView view{looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {800, 800}};
    Orbit light{7.5, 90.0, 80.0};  // in front, near the top
    Orbit moved = dragged_to(view, light, drawn_at(view, light) + glm::dvec2(0.0, -300.0));
    CHECK(moved.radius == 7.5);
    CHECK(moved.phi_deg <= 90.0);
    CHECK(moved.phi_deg >= -90.0);
}

TEST_CASE("a window with no area leaves the light where it is", "[drag]") {
    WindowView view{looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {0, 0}};
    Orbit light{10.0, 60.0, 20.0};
    CHECK(light_under_cursor(view, light, {}, {10.0, 10.0}) == light);
}

}  // namespace phonglab::app
