// The camera: look-at view, projection of any framebuffer, degenerate cameras, and the orbit camera
// through the poles and back.
#include "phonglab/core/model/camera.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "catch_compat.h"
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

using namespace phonglab;

namespace {

double max_abs_difference(const glm::dmat4& a, const glm::dmat4& b) {
    double largest = 0.0;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            largest = std::max(largest, std::abs(a[column][row] - b[column][row]));
    return largest;
}

bool finite(const glm::dmat4& m) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            if (!std::isfinite(m[column][row])) return false;
    return true;
}

glm::dvec3 transform_point(const glm::dmat4& m, glm::dvec3 p) {
    return glm::dvec3(m * glm::dvec4(p, 1.0));
}

double angle_between(double a, double b) {
    return std::abs(wrap_degrees(a - b));
}

std::string describe(const Camera& c) {
    std::ostringstream text;
    auto put = [&](const char* name, glm::dvec3 p) {
        text << name << " (" << p.x << ", " << p.y << ", " << p.z << ") ";
    };
    put("eye", c.eye);
    put("target", c.target);
    put("up", c.up);
    text << "fovy " << c.fovy_deg << " near " << c.near << " far " << c.far;
    return text.str();
}

Camera lens_at(glm::dvec3 target) {
    Camera lens;
    lens.target = target;
    lens.fovy_deg = 55.0;
    lens.near = 0.5;
    lens.far = 80.0;
    return lens;
}

}  // namespace

TEST_CASE("view_matrix equals glm::lookAt and puts the eye at the origin looking down -z", "[camera]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
    auto point = [&] { return glm::dvec3(coordinate(rng), coordinate(rng), coordinate(rng)); };
    for (int i = 0; i < 1000; ++i) {
        Camera camera;
        camera.eye = point();
        camera.target = point();
        camera.up = point();
        if (camera_problem(camera)) continue;
        INFO(describe(camera));
        glm::dmat4 view = view_matrix(camera);
        CHECK(view == glm::lookAt(camera.eye, camera.target, camera.up));
        // Independent of glm: the eye goes to 0, the target to (0, 0, −distance), and up into the
        // upper half of the x = 0 plane; the rotation is orthonormal. The sizes here are below 200,
        // so 1e-12 is a few hundred ulps.
        double distance = glm::length(camera.target - camera.eye);
        CHECK(glm::length(transform_point(view, camera.eye)) <= 1e-12);
        CHECK(glm::length(transform_point(view, camera.target) - glm::dvec3(0.0, 0.0, -distance)) <= 1e-12);
        glm::dvec3 up_in_view = glm::dmat3(view) * camera.up;
        CHECK(std::abs(up_in_view.x) <= 1e-12);
        CHECK(up_in_view.y > 0.0);
        glm::dmat3 rotation(view);
        CHECK(max_abs_difference(glm::dmat4(glm::transpose(rotation) * rotation), glm::dmat4(1.0)) <= 1e-14);
    }
}

TEST_CASE("projection_matrix is finite for any framebuffer", "[camera]") {
    Camera camera;  // fovy 70, near 0.1, far 300
    glm::dmat4 square = projection_matrix(camera, 1, 1);
    CHECK(finite(square));
    CHECK(projection_matrix(camera, 0, 0) == square);  // a zero-sized window gets aspect 1
    CHECK(projection_matrix(camera, 0, 480) == square);
    CHECK(projection_matrix(camera, 640, 0) == square);
    CHECK(projection_matrix(camera, -640, 480) == square);

    glm::dmat4 wide = projection_matrix(camera, 4096, 64);  // aspect 64
    CHECK(finite(wide));
    double focal = 1.0 / std::tan(glm::radians(35.0));
    CHECK(wide[1][1] == Approx(focal).epsilon(1e-15));
    CHECK(wide[0][0] == Approx(focal / 64.0).epsilon(1e-15));
    CHECK(projection_matrix(camera, 64, 4096)[0][0] == Approx(focal * 64.0).epsilon(1e-15));
    // gluPerspective's depth: the near plane maps to z = −1, the far plane to +1 (after the divide).
    auto ndc_z = [&](double z_eye) {
        glm::dvec4 clip = wide * glm::dvec4(0.0, 0.0, z_eye, 1.0);
        return clip.z / clip.w;
    };
    CHECK(ndc_z(-camera.near) == Approx(-1.0).epsilon(1e-12));
    CHECK(ndc_z(-camera.far) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("camera_problem catches each degenerate camera", "[camera]") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(camera_problem(Camera{}) == nullptr);
    struct Case {
        const char* name;
        void (*spoil)(Camera&);
        const char* expected;  // a word the message must contain
    };
    const Case cases[] = {
        {"eye on the target", [](Camera& c) { c.eye = c.target; }, "eye"},
        {"up zero", [](Camera& c) { c.up = glm::dvec3(0.0); }, "zero"},
        {"up along the view", [](Camera& c) { c.up = c.target - c.eye; }, "parallel"},
        {"up against the view", [](Camera& c) { c.up = c.eye - c.target; }, "parallel"},
        {"up 1e-12 off the view", [](Camera& c) { c.up = glm::dvec3(1e-12, 0.0, 1.0); }, "parallel"},
        {"near 0", [](Camera& c) { c.near = 0.0; }, "near"},
        {"near negative", [](Camera& c) { c.near = -1.0; }, "near"},
        {"far equal to near", [](Camera& c) { c.far = c.near; }, "far"},
        {"far below near", [](Camera& c) { c.far = c.near / 2.0; }, "far"},
        {"fovy 0", [](Camera& c) { c.fovy_deg = 0.0; }, "fovy"},
        {"fovy 180", [](Camera& c) { c.fovy_deg = 180.0; }, "fovy"},
        {"fovy negative", [](Camera& c) { c.fovy_deg = -70.0; }, "fovy"},
        {"fovy NaN", [](Camera& c) { c.fovy_deg = nan; }, "fovy"},
        {"near NaN", [](Camera& c) { c.near = nan; }, "near"},
        {"far NaN", [](Camera& c) { c.far = nan; }, "far"},
        {"far infinite", [](Camera& c) { c.far = inf; }, "finite"},
        {"eye infinite", [](Camera& c) { c.eye.x = inf; }, "finite"},
        {"target NaN", [](Camera& c) { c.target.y = nan; }, "finite"},
        {"up infinite", [](Camera& c) { c.up.y = inf; }, "finite"},
    };
    for (const Case& bad : cases) {
        Camera camera;
        bad.spoil(camera);
        const char* problem = camera_problem(camera);
        INFO(bad.name << ": " << (problem ? problem : "(no problem reported)"));
        CHECK(problem != nullptr);
        if (problem) CHECK(std::strstr(problem, bad.expected) != nullptr);
    }
    // Not degenerate: up need only not be parallel, and 1e-6 off the view is plenty for lookAt.
    Camera slanted;
    slanted.up = glm::dvec3(1e-6, 0.0, 1.0);
    CHECK(camera_problem(slanted) == nullptr);
}

TEST_CASE("every camera camera_problem accepts makes a finite view and projection", "[camera]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> coordinate(-100.0, 100.0), fovy(0.5, 179.5), unit(0.0, 1.0);
    auto point = [&] { return glm::dvec3(coordinate(rng), coordinate(rng), coordinate(rng)); };
    int accepted = 0;
    for (int i = 0; i < 10000; ++i) {
        Camera camera;
        camera.eye = point();
        camera.target = unit(rng) < 0.05 ? camera.eye : point();
        camera.up = unit(rng) < 0.05 ? camera.target - camera.eye : point();
        camera.fovy_deg = fovy(rng);
        camera.near = std::pow(10.0, -4.0 + 5.0 * unit(rng));
        camera.far = camera.near + std::pow(10.0, -3.0 + 7.0 * unit(rng));
        if (camera_problem(camera)) continue;
        ++accepted;
        INFO(describe(camera));
        CHECK(finite(view_matrix(camera)));
        CHECK(finite(projection_matrix(camera, 1 + i % 4096, 1 + (i * 7) % 4096)));
    }
    CHECK(accepted > 8000);  // the sweep mostly tests real cameras
}

TEST_CASE("orbit_camera is finite at phi = ±90 exactly and continuous through it", "[camera]") {
    const Camera lens = lens_at({1.0, 2.0, 3.0});
    const double step_deg = 1e-6;
    // The view's entries are unit-vector components (moving by ≤ the angle, 1.75e-8 rad) and
    // translations −dot(axis, eye) (moving by ≤ the angle times |eye| ≤ 14): 4e-7 bounds both.
    const double tolerance = glm::radians(step_deg) * (1.0 + glm::length(lens.target) + 10.0) * 1.5;
    for (double theta : {-180.0, -100.0, 0.0, 30.0, 90.0, 135.0}) {
        for (double pole : {90.0, -90.0}) {
            CAPTURE(theta, pole);
            Camera at_pole = orbit_camera(lens, {10.0, theta, pole});
            CHECK(camera_problem(at_pole) == nullptr);
            glm::dmat4 view = view_matrix(at_pole);
            REQUIRE(finite(view));
            for (double side : {-1.0, 1.0}) {
                glm::dmat4 beside = view_matrix(orbit_camera(lens, {10.0, theta, pole + side * step_deg}));
                CAPTURE(side);
                CHECK(max_abs_difference(view, beside) <= tolerance);
            }
        }
    }
}

TEST_CASE("orbit_camera matches lookAt with up (0, sign cos phi, 0) wherever that is defined", "[camera]") {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> angle(-180.0, 180.0), radius(1.0, 50.0);
    const Camera lens = lens_at({1.0, 2.0, 3.0});
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
        Orbit orbit{radius(rng), angle(rng), angle(rng)};
        double cos_phi = cos_sin_deg(orbit.phi_deg).cos;
        if (std::abs(cos_phi) < 1e-3) continue;  // lookAt's up is (nearly) parallel to the view there
        Camera camera = orbit_camera(lens, orbit);
        CAPTURE(orbit.radius, orbit.theta_deg, orbit.phi_deg);
        CHECK(camera.eye == lens.target + orbit_offset(orbit));
        CHECK(camera.target == lens.target);
        CHECK(camera.fovy_deg == lens.fovy_deg);
        CHECK(camera.near == lens.near);
        CHECK(camera.far == lens.far);
        glm::dmat4 expected =
            glm::lookAt(camera.eye, lens.target, glm::dvec3(0.0, cos_phi > 0.0 ? 1.0 : -1.0, 0.0));
        // lookAt normalises forward × up, of length |cos φ|: eye − target's rounding (~1e-14 here)
        // grows by 1/|cos φ| in its right vector, and by |eye| in the translation.
        double tolerance = 1e-14 * (1.0 + glm::length(camera.eye)) / std::abs(cos_phi);
        double difference = max_abs_difference(view_matrix(camera), expected);
        worst = std::max(worst, difference / tolerance);
        CHECK(difference <= tolerance);
    }
    INFO("worst difference / tolerance: " << worst);
    CHECK(worst <= 1.0);
}

TEST_CASE("camera_orbit gives back the orbit, beyond ±90 degrees and at the poles too", "[camera]") {
    const Camera lens = lens_at({1.0, 2.0, 3.0});
    auto check_round_trip = [&](const Orbit& orbit) {
        Camera camera = orbit_camera(lens, orbit);
        Orbit back = camera_orbit(camera);
        CAPTURE(orbit.radius, orbit.theta_deg, orbit.phi_deg, back.radius, back.theta_deg, back.phi_deg);
        // The eye is rounded to ~1e-15 relative; atan2 then gives angles to ~1e-13°; 1e-9° is ample.
        CHECK(back.radius == Approx(orbit.radius).epsilon(1e-14));
        CHECK(angle_between(back.theta_deg, orbit.theta_deg) <= 1e-9);
        CHECK(angle_between(back.phi_deg, orbit.phi_deg) <= 1e-9);
        CHECK(back.theta_deg >= -180.0);
        CHECK(back.theta_deg < 180.0);
        CHECK(back.phi_deg >= -180.0);
        CHECK(back.phi_deg < 180.0);
        CHECK(max_abs_difference(view_matrix(orbit_camera(lens, back)), view_matrix(camera)) <= 1e-12);
    };
    for (double theta = -180.0; theta < 180.0; theta += 15.0)
        for (double phi = -180.0; phi < 180.0; phi += 15.0) check_round_trip({7.0, theta, phi});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-180.0, 180.0), radius(0.5, 50.0);
    for (int i = 0; i < 2000; ++i) check_round_trip({radius(rng), angle(rng), angle(rng)});
}

TEST_CASE("camera_orbit of a camera that was not made by orbit_camera", "[camera]") {
    Camera front;  // eye (0, 0, 10), target 0, up (0, 1, 0): the lab's default view
    Orbit orbit = camera_orbit(front);
    CHECK(orbit.radius == 10.0);
    CHECK(orbit.theta_deg == 90.0);
    CHECK(orbit.phi_deg == 0.0);

    Camera upside_down = front;
    upside_down.up = {0.0, -1.0, 0.0};
    Orbit flipped = camera_orbit(upside_down);  // the same eye seen from beyond the pole
    CHECK(angle_between(flipped.theta_deg, -90.0) <= 1e-12);
    CHECK(angle_between(flipped.phi_deg, 180.0) <= 1e-12);

    Camera top_down;  // straight down from above, screen-up towards −z
    top_down.eye = {0.0, 10.0, 0.0};
    top_down.up = {0.0, 0.0, -1.0};
    Camera raised;  // from above and in front, up not perpendicular to the view
    raised.eye = {3.0, 8.0, 10.0};
    raised.target = {1.0, 0.0, -2.0};
    for (const Camera& camera : {front, upside_down, top_down, raised}) {
        INFO(describe(camera));
        Camera rebuilt = orbit_camera(camera, camera_orbit(camera));
        CHECK(max_abs_difference(view_matrix(rebuilt), view_matrix(camera)) <= 1e-12);
    }
}
