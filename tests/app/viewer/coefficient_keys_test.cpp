// K and the ± keys on the coefficients beside the light colours: each one's step, its clamp and the
// console line, and that no sequence of keys leaves a scene the scene file would refuse.
#include <random>

#include "catch_compat.h"

#include "key_presses.h"

#include "app/viewer/coefficient_keys.h"
#include "phonglab/app/viewer/controller.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/model/lines.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::app {
namespace {

using namespace key_presses;

// The default scene with coefficient `coefficient` selected.
ViewerState on(int coefficient) {
    ViewerState s = pressed(initial_state(default_scene(), 800), Key::k);
    return pressed(s, Key::k, coefficient);
}

// The values `key` reaches from `s`, pressed `times` times.
std::vector<double> walk(ViewerState s, Key key, int times) {
    std::vector<double> values;
    for (int i = 0; i < times; ++i) {
        s = press(s, key).state;
        values.push_back(coefficient_value(s.scene, s.light, s.coefficient));
    }
    return values;
}

}  // namespace

TEST_CASE("K selects k_a.R first, then steps round the fourteen and wraps, Shift+K goes back", "[controller]") {
    // The scene file's names for k_a.R … k_s.B, n, a, b, c and the radius.
    const char* expected[] = {"material.ambient.R",  "material.ambient.G",   "material.ambient.B",
                              "material.diffuse.R",  "material.diffuse.G",   "material.diffuse.B",
                              "material.specular.R", "material.specular.G",  "material.specular.B",
                              "material.shininess",  "attenuation.constant", "attenuation.linear",
                              "attenuation.quadratic", "orbit.radius"};
    ViewerState s = initial_state(default_scene(), 800);
    Update first = press(s, Key::k);
    CHECK(first.state.tuning_coefficient);
    CHECK(selection_name(first.state) == "material.ambient.R");
    CHECK(only_line(first).ends_with("[material.ambient.R]"));
    s = first.state;
    for (int i = 1; i <= kCoefficientCount + 1; ++i) {
        Update u = press(s, Key::k);
        s = u.state;
        INFO("press " << i);
        CHECK(selection_name(s) == expected[i % kCoefficientCount]);
        CHECK(only_line(u).ends_with(std::string(expected[i % kCoefficientCount]) + "]"));
    }
    CHECK(selection_name(shifted(s, Key::k).state) == "material.ambient.R");
    SECTION("C goes back to the colour component it had, and ± change it again") {
        ViewerState c = press(pressed(initial_state(default_scene(), 800), Key::c, 4), Key::k).state;
        Update back = press(c, Key::c);
        CHECK_FALSE(back.state.tuning_coefficient);
        CHECK(selection_name(back.state) == "diffuse.G");
        CHECK(only_line(back).ends_with("[diffuse.G]"));
        ViewerState up = press(back.state, Key::down).state;
        CHECK(up.scene.lights[0].diffuse.g == 0.7);
        CHECK(up.scene.material == default_scene().material);
    }
}

TEST_CASE("the material's colours step by tenths in [0, 1], with the colour keys' console line", "[controller]") {
    ViewerState s = on(4);  // k_d.G
    REQUIRE(s.scene.material.diffuse.g == 1.0);
    Update down = press(s, Key::down);
    CHECK(down.state.scene.material.diffuse == glm::dvec3(1.0, 0.9, 1.0));
    CHECK(only_line(down) ==
          "material  ambient (k_a) 1.00 1.00 1.00  diffuse (k_d) 1.00 0.90 1.00  specular (k_s) 1.00 1.00 1.00  shininess (n) 20  [material.diffuse.G]");
    CHECK(only_line(press(s, Key::up)).ends_with("[material.diffuse.G] (clamped: 1.00 is the top)"));
    std::vector<double> values = walk(s, Key::minus, 11);
    CHECK(values[9] == 0.0);
    CHECK(values[4] == 0.5);
    Update bottom = press(pressed(s, Key::minus, 10), Key::minus);
    CHECK(only_line(bottom).ends_with("(clamped: 0.00 is the bottom)"));
    CHECK(down.state.scene.lights == default_scene().lights);  // the lights keep their colours
}

TEST_CASE("n climbs the 1-2-5 ladder to 10000, down to 0, and stops at 128 for fixed-function", "[controller]") {
    ViewerState s = on(kShininessCoefficient);
    REQUIRE(s.scene.material.shininess == 20.0);
    CHECK(walk(s, Key::up, 3) == std::vector<double>{50.0, 100.0, 200.0});
    CHECK(walk(s, Key::down, 6) == std::vector<double>{10.0, 5.0, 2.0, 1.0, 0.0, 0.0});
    CHECK(only_line(press(s, Key::up)) ==
          "material  ambient (k_a) 1.00 1.00 1.00  diffuse (k_d) 1.00 1.00 1.00  specular (k_s) 1.00 1.00 1.00  shininess (n) 50  [material.shininess]");
    CHECK(only_line(press(pressed(s, Key::down, 5), Key::down)).ends_with("[material.shininess] (clamped: 0 is the bottom)"));
    CHECK(only_line(press(pressed(s, Key::up, 20), Key::up)).ends_with("shininess (n) 10000  [material.shininess] (clamped: 10000 is the top)"));
    SECTION("fixed-function: 100 goes to 128, its top, and stays") {
        ViewerState fixed = pressed(s, Key::up, 2);
        fixed.scene.lighting.model.model = LightingModel::fixed_function;
        Update to_top = press(fixed, Key::up);
        CHECK(to_top.state.scene.material.shininess == 128.0);
        CHECK(only_line(to_top).ends_with("shininess (n) 128  [material.shininess] (clamped: 128 is the fixed-function model's top)"));
        CHECK(press(to_top.state, Key::up).state.scene.material.shininess == 128.0);
        CHECK(press(to_top.state, Key::down).state.scene.material.shininess == 100.0);
    }
    SECTION("a value off the ladder goes to the next rung") {
        s.scene.material.shininess = 37.5;
        CHECK(walk(s, Key::up, 1) == std::vector<double>{50.0});
        CHECK(walk(s, Key::down, 1) == std::vector<double>{20.0});
    }
}

TEST_CASE("a, b and c climb 0, 1e-6 … 1e6 in 1-2-5 steps and are never all 0", "[controller]") {
    ViewerState b = on(11);
    REQUIRE(b.scene.lights[0].attenuation.linear == 0.05);
    CHECK(walk(b, Key::up, 3) == std::vector<double>{0.1, 0.2, 0.5});
    CHECK(walk(b, Key::down, 2) == std::vector<double>{0.02, 0.01});
    CHECK(only_line(press(b, Key::up)) == "light 0  constant (a) 1  linear (b) 0.1  quadratic (c) 0.001  radius 10.00  [attenuation.linear]");
    ViewerState c = on(12);
    std::vector<double> down = walk(c, Key::down, 11);
    CHECK(down[0] == 0.0005);
    CHECK(down[8] == 1e-6);
    CHECK(down[9] == 0.0);
    CHECK(down[10] == 0.0);
    CHECK(only_line(press(pressed(c, Key::down, 10), Key::down)).ends_with("(clamped: 0 is the bottom)"));
    CHECK(only_line(press(pressed(c, Key::up, 30), Key::up)).ends_with("quadratic (c) 1e+06  radius 10.00  [attenuation.quadratic] (clamped: 1e+06 is the top)"));
    SECTION("a cannot go to 0 where b and c are 0") {
        ViewerState a = on(10);
        a.scene.lights[0].attenuation = {1e-6, 0.0, 0.0};
        Update u = press(a, Key::down);
        CHECK(u.state.scene.lights[0].attenuation.constant == 1e-6);
        CHECK(only_line(u).ends_with("(clamped: constant, linear and quadratic cannot all be 0 (the light would be infinitely bright))"));
    }
}

TEST_CASE("the orbit radius steps by whole units, up to 1e6, down to where the marker clears the object",
          "[controller]") {
    ViewerState s = on(kRadiusCoefficient);
    CHECK(walk(s, Key::up, 2) == std::vector<double>{11.0, 12.0});
    CHECK(only_line(press(s, Key::up)) == "light 0  constant (a) 1  linear (b) 0.05  quadratic (c) 0.001  radius 11.00  [orbit.radius]");
    s.scene.lights[0].orbit.radius = 10.5;
    CHECK(walk(s, Key::down, 1) == std::vector<double>{10.0});
    for (Shape shape : {Shape::egg, Shape::sphere})
        for (double phi : {-90.0, -40.0, 0.0, 20.0, 75.0, 90.0}) {
            ViewerState at = s;
            at.scene.object.shape = shape;
            at.scene.lights[0].orbit.phi_deg = phi;
            ViewerState low = pressed(at, Key::down, 40);
            const SceneLight& light = low.scene.lights[0];
            INFO((shape == Shape::egg ? "egg" : "sphere") << " phi " << phi << " radius " << light.orbit.radius);
            CHECK(light.orbit.radius == lowest_light_radius(at.scene.object, light.orbit));
            CHECK(distance_to_object(at.scene.object, light_position(light)) > kMarkerRadius);
            SceneLight closer = light;
            closer.orbit.radius -= 1.0;
            CHECK(distance_to_object(at.scene.object, light_position(closer)) <= kMarkerRadius);
            Update refused = press(low, Key::down);
            CHECK(refused.state.scene == low.scene);
            CHECK(only_line(refused).find("(clamped: the marker would touch the") != std::string::npos);
        }
    s.scene.lights[0].orbit.radius = 999999.5;
    Update top = press(press(s, Key::up).state, Key::up);
    CHECK(top.state.scene.lights[0].orbit.radius == 1e6);
    CHECK(only_line(top).ends_with("(clamped: 1000000 is the top)"));
}

TEST_CASE("a, b, c and the radius are the selected light's, and a scene without lights says so", "[controller]") {
    ViewerState s = pressed(on(kRadiusCoefficient), Key::tab);
    REQUIRE(s.light == 1);
    ViewerState up = press(s, Key::up).state;
    CHECK(up.scene.lights[1].orbit.radius == default_scene().lights[1].orbit.radius + 1.0);
    CHECK(up.scene.lights[0] == default_scene().lights[0]);
    Scene none = default_scene();
    none.lights.clear();
    ViewerState empty = pressed(pressed(initial_state(none, 800), Key::k), Key::k, 10);
    CHECK(only_line(press(empty, Key::up)) == "no lights in the scene: attenuation.constant belongs to a light");
    CHECK(press(empty, Key::up).state.scene == none);
    CHECK(only_line(press(pressed(initial_state(none, 800), Key::k), Key::down)).ends_with("[material.ambient.R]"));
}

TEST_CASE("Tab shows the light's a, b, c and radius, and R forgets the coefficient selection", "[controller]") {
    Update tab = press(on(11), Key::tab);
    REQUIRE(tab.lines.size() == 4);
    CHECK(tab.lines[3] == "light 1  constant (a) 1  linear (b) 0.05  quadratic (c) 0.001  radius 10.00  [attenuation.linear]");
    ViewerState reset = press(press(on(11), Key::up).state, Key::r).state;
    CHECK_FALSE(reset.tuning_coefficient);
    CHECK(reset.coefficient == 0);
    CHECK(reset.scene == default_scene());
}

TEST_CASE("after K the help shows a, b, c and the material in the colours' place, the selection bracketed",
          "[controller]") {
    HelpText help = help_text(on(kShininessCoefficient), {42});
    CHECK(std::vector<std::string>(help.status.begin(), help.status.begin() + 5) ==
          std::vector<std::string>{"light 0 of 2  a 1  b 0.05  c 0.001", "theta 60.0  phi 20.0  radius 10.00",
                                   "material k_a  1.00   1.00   1.00   n [20]", "material k_d  1.00   1.00   1.00 ",
                                   "material k_s  1.00   1.00   1.00 "});
    CHECK(help.status.size() == help_text(initial_state(default_scene(), 800), {42}).status.size());
    CHECK(help_text(on(kRadiusCoefficient), {42}).status[1] == "theta 60.0  phi 20.0  radius [10.00]");
    CHECK(help_text(on(11), {42}).status[0] == "light 0 of 2  a 1  b [0.05]  c 0.001");
    CHECK(help_text(on(4), {42}).status[3] == "material k_d  1.00  [1.00]  1.00 ");
    CHECK(window_title(on(kShininessCoefficient), 2.0) == "phonglab — light 0 material.shininess — 2.0 ms");
    CHECK(help_text(press(on(4), Key::c).state, {42}).status[2] == "ambient  [0.10]  0.10   0.00 ");
}

TEST_CASE("a held key at a coefficient's end says so once, then stays quiet", "[controller]") {
    ViewerState top = pressed(on(0), Key::up, 1);  // k_a.R is 1.00 already
    CHECK(held(top, Key::up).lines.empty());
    CHECK(held(top, Key::down).lines.size() == 1);
}

TEST_CASE("a held key that runs into a coefficient's end says so once, as a press there does", "[controller]") {
    SECTION("k_d.R held up from 0.80") {
        ViewerState s = on(3);
        s.scene.material.diffuse.r = 0.8;
        Update u = press(s, Key::up);
        u = held(u.state, Key::up);
        CHECK(only_line(u).find("clamped") == std::string::npos);
        u = held(u.state, Key::up);
        CHECK(only_line(u) == only_line(press(u.state, Key::up)));
        CHECK(u.lines[0].find("(clamped: 1.00 is the top)") != std::string::npos);
        CHECK(held(u.state, Key::up).lines.empty());
    }
    SECTION("the radius held down to the lowest one the marker allows") {
        Update u = press(on(kRadiusCoefficient), Key::down);
        for (int repeat = 0; repeat < 20 && u.lines.size() == 1 && u.lines[0].find("clamped") == std::string::npos;
             ++repeat)
            u = held(u.state, Key::down);
        CHECK(only_line(u).find("(clamped: the marker would touch the egg below radius") != std::string::npos);
        CHECK(held(u.state, Key::down).lines.empty());
    }
    SECTION("n held up past the fixed-function model's 128: said once where it stops") {
        ViewerState s = on(kShininessCoefficient);
        s.scene.lighting.model.model = LightingModel::fixed_function;
        s.scene.material.shininess = 50.0;
        Update u = press(s, Key::up);
        u = held(u.state, Key::up);
        CHECK(only_line(u).find("(clamped: 128 is the fixed-function model's top)") != std::string::npos);
        CHECK(held(u.state, Key::up).lines.empty());
    }
}

TEST_CASE("no sequence of coefficient keys leaves a scene the scene file refuses", "[controller]") {
    std::mt19937 random(7);
    const Key keys[] = {Key::k, Key::k, Key::c, Key::up, Key::up, Key::down, Key::down, Key::down, Key::tab, Key::m};
    ViewerState s = pressed(initial_state(default_scene(), 800), Key::k);
    for (int i = 0; i < 20000; ++i) {
        Key key = keys[random() % std::size(keys)];
        bool shift = random() % 3 == 0;
        s = handle_event(s, KeyEvent{key, /*repeat=*/random() % 2 == 0, shift}).state;
        std::string problem = scene_problem(s.scene);
        INFO("press " << i << ": " << problem);
        REQUIRE(problem.empty());
    }
}

}  // namespace phonglab::app
