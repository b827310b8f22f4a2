// The left drag from the camera's point of view: the marker goes where the mouse goes, from any
// camera (docs/viewer.md: the marker follows the mouse on screen).
#include <cmath>
#include <random>

#include "catch_compat.h"
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include "phonglab/app/light_drag.h"
#include "phonglab/core/frame.h"

namespace phonglab::app {
namespace {

constexpr int kSize = 800;
const double kPix2Angle = pix2angle_deg(kSize);

Camera looking_from(glm::dvec3 eye, glm::dvec3 up) {
    Camera camera;
    camera.eye = eye;
    camera.up = up;
    return camera;
}

// The marker's centre in window pixels (y down), as the renderer draws it at kSize².
glm::dvec2 on_window(const Camera& camera, const Orbit& light) {
    Scene scene;
    scene.camera = camera;
    glm::dvec4 clip = frame_setup(scene, kSize, kSize).projection * view_matrix(camera) *
                      glm::dvec4(orbit_offset(light), 1.0);
    glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x + 1.0) / 2.0 * kSize, (1.0 - ndc.y) / 2.0 * kSize};
}

// Where a drag of `delta` pixels takes the marker, minus where it was.
glm::dvec2 marker_moved(const Camera& camera, const Orbit& light, glm::dvec2 delta) {
    glm::dvec2 sense = light_drag_sense(camera, light);
    return on_window(camera, light_dragged(camera, light, delta, sense, kPix2Angle)) -
           on_window(camera, light);
}

double degrees_between(glm::dvec2 a, glm::dvec2 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

const glm::dvec2 kDirections[] = {
    {20.0, 0.0}, {-20.0, 0.0}, {0.0, -20.0}, {0.0, 20.0}};  // right left up down

}  // namespace

TEST_CASE("the marker follows the mouse from the front, from above the pole and upside down", "[drag]") {
    struct View {
        const char* name;
        Camera camera;
        Orbit light;
    };
    const View views[] = {
        {"default camera", looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {10.0, 60.0, 20.0}},
        {"above the pole", looking_from({0.0, 20.0, 0.0}, {0.0, 0.0, -1.0}), {10.0, 60.0, 50.0}},
        {"upside down", looking_from({0.0, 0.0, 20.0}, {0.0, -1.0, 0.0}), {10.0, 60.0, 20.0}},
        {"far side, from the front", looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0}), {10.0, -60.0, 20.0}},
    };
    for (const View& view : views)
        for (glm::dvec2 drag : kDirections) {
            glm::dvec2 moved = marker_moved(view.camera, view.light, drag);
            INFO(view.name << ": drag (" << drag.x << ", " << drag.y << ") moved the marker (" << moved.x
                           << ", " << moved.y << ")");
            CHECK(glm::length(moved) > 10.0);
            CHECK(degrees_between(moved, drag) < 20.0);
        }
}

TEST_CASE("the lab's formula read literally moves the default view's light against the mouse", "[drag]") {
    // The failure this guards against: θ += dx·pix2angle from the default camera.
    Camera camera = looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0});
    Orbit light{10.0, 60.0, 20.0};
    Orbit literal = orbit_dragged(light, 60.0, 0.0, kPix2Angle);
    CHECK(on_window(camera, literal).x < on_window(camera, light).x);  // left, for a drag right
    CHECK(marker_moved(camera, light, {60.0, 0.0}).x > 0.0);
}

// How far from edge-on the eye sees the light's path for a drag along `axis` of the screen (0: x,
// 1: y), in degrees: the path is a circle about the camera's other screen axis through the orbit's
// centre, and where the line of sight touches that circle the marker turns, whatever the turn's sign.
double degrees_from_edge_on(const Camera& camera, const Orbit& light, int axis) {
    glm::dmat4 view = view_matrix(camera);
    glm::dvec3 point(view * glm::dvec4(orbit_offset(light), 1.0)),
        centre(view * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    int across = axis == 0 ? 0 : 1;  // the circle lies in the plane of this eye axis and z
    glm::dvec2 q(point[across], point.z), c(centre[across], centre.z);
    double cosine = glm::dot(glm::normalize(q), glm::normalize(q - c));
    return glm::degrees(std::asin(std::min(1.0, std::abs(cosine))));
}

TEST_CASE("over a seeded sweep of cameras and lights in view, a short drag goes the mouse's way", "[drag]") {
    std::mt19937 random(1212);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int checked = 0;
    double worst = 0.0;
    while (checked < 2000) {
        Orbit eye_orbit{5.0 + 30.0 * (unit(random) + 1.0), 180.0 * unit(random), 180.0 * unit(random)};
        Camera camera = orbit_camera(Camera{}, eye_orbit);
        Orbit light{10.0, 180.0 * unit(random), 90.0 * unit(random)};
        glm::dvec2 at = on_window(camera, light);
        glm::dvec4 eye_space = view_matrix(camera) * glm::dvec4(orbit_offset(light), 1.0);
        if (eye_space.z > -1.0 || at.x < 50 || at.x > 750 || at.y < 50 || at.y > 750)
            continue;  // out of view
        ++checked;
        for (glm::dvec2 drag : kDirections) {
            if (degrees_from_edge_on(camera, light, drag.x != 0.0 ? 0 : 1) < 10.0) continue;
            glm::dvec2 small = drag / 20.0;  // one pixel: the direction the marker sets off in
            glm::dvec2 moved = marker_moved(camera, light, small);
            double angle = degrees_between(moved, small);
            worst = std::max(worst, angle);
            INFO("camera " << eye_orbit.radius << " " << eye_orbit.theta_deg << " " << eye_orbit.phi_deg
                           << ", light " << light.theta_deg << " " << light.phi_deg << ": (" << moved.x
                           << ", " << moved.y << ")");
            REQUIRE(angle < 90.0);  // never against the mouse
        }
    }
    WARN("worst angle between the drag and the marker's path: " << worst << " degrees over " << checked
                                                                << " views");
}

TEST_CASE("a drag keeps the radius and writes φ between −90° and 90°", "[drag]") {
    Camera camera = looking_from({0.0, 0.0, 20.0}, {0.0, 1.0, 0.0});
    Orbit light{7.5, 90.0, 80.0};  // in front, near the top
    Orbit moved =
        light_dragged(camera, light, {0.0, -40.0}, {1.0, 1.0}, kPix2Angle);  // 18° up, over the pole
    CHECK(moved.radius == 7.5);
    CHECK(moved.phi_deg == Approx(82.0).margin(1e-9));  // 80 + 18 = 98: over the top and down the far side
    CHECK(moved.theta_deg == Approx(-90.0).margin(1e-9));
}

}  // namespace phonglab::app
