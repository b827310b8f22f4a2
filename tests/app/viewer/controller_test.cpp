// The viewer's controller without a window: every binding, the 0.1 grid, drags and the console lines.
#include <cstdio>
#include <random>

#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include "catch_compat.h"

#include "key_presses.h"

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/scene/camera_clearance.h"

namespace phonglab::app {
namespace {

SceneLight light_with(glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double theta_deg) {
    SceneLight light;
    light.ambient = ambient;
    light.diffuse = diffuse;
    light.specular = specular;
    light.orbit = {10.0, theta_deg, 0.0};
    return light;
}

// The lab's two lights: the seed's yellow one in front, a blue one behind.
Scene two_lights() {
    Scene scene;
    scene.lights = {light_with({0.1, 0.1, 0.0}, {0.8, 0.8, 0.0}, {1.0, 1.0, 1.0}, 90.0),
                    light_with({0.0, 0.0, 0.1}, {0.0, 0.3, 0.8}, {1.0, 1.0, 1.0}, -90.0)};
    return scene;
}

Scene lights(int count) {
    Scene scene;
    for (int i = 0; i < count; ++i)
        scene.lights.push_back(light_with(glm::dvec3(0.0), glm::dvec3(0.5), glm::dvec3(1.0), 45.0 * i));
    return scene;
}

using namespace key_presses;

double& selected_value(ViewerState& s) {
    SceneLight& light = s.scene.lights.at(s.light);
    glm::dvec3* colours[] = {&light.ambient, &light.diffuse, &light.specular};
    return (*colours[s.component / 3])[s.component % 3];
}

}  // namespace

TEST_CASE("the viewer starts on light 0, ambient R, no drag, help off", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    CHECK(s.light == 0);
    CHECK(s.component == 0);
    CHECK(component_name(s.component) == "ambient.R");
    CHECK(s.drag == Drag::none);
    CHECK_FALSE(s.help);
    CHECK(s.window_width == 800);
    CHECK(s.scene.lights == two_lights().lights);
}

TEST_CASE("the colour line has exactly the documented form", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    s.scene.lights[0].diffuse = {0.8, 0.7, 0.0};
    s.component = 4;
    CHECK(colour_line(s) ==
          "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.70 0.00  specular 1.00 1.00 1.00  [diffuse.G]");
    s.light = 1;
    s.component = 8;
    CHECK(colour_line(s) ==
          "light 1  ambient 0.00 0.00 0.10  diffuse 0.00 0.30 0.80  specular 1.00 1.00 1.00  [specular.B]");
}

TEST_CASE("Down on diffuse G prints the colour line the README shows", "[controller]") {
    ViewerState s = pressed(initial_state(two_lights(), 800), Key::c, 4);
    Update u = press(s, Key::down);
    CHECK(only_line(u) ==
          "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.70 0.00  specular 1.00 1.00 1.00  [diffuse.G]");
    CHECK(u.state.scene.lights[0].diffuse.g == 0.7);
    CHECK(u.effects.empty());
}

TEST_CASE("C cycles the nine components in order and wraps", "[controller]") {
    const char* expected[] = {"ambient.R", "ambient.G",  "ambient.B",  "diffuse.R", "diffuse.G",
                              "diffuse.B", "specular.R", "specular.G", "specular.B"};
    ViewerState s = initial_state(two_lights(), 800);
    for (int i = 1; i <= 10; ++i) {
        Update u = press(s, Key::c);
        s = u.state;
        INFO("press " << i);
        CHECK(component_name(s.component) == expected[i % 9]);
        std::string tag =
            std::string(expected[i % 9]) + "]";  // "[" + … trips GCC 12's -Wrestrict (PR 105329)
        CHECK(only_line(u).ends_with(tag));
    }
    CHECK(s.component == 1);  // ten presses: once around and one more
}

TEST_CASE("Up and = raise, Down and - lower the selected component only", "[controller]") {
    for (Key up : {Key::up, Key::equal}) {
        ViewerState s = press(initial_state(two_lights(), 800), up).state;
        CHECK(s.scene.lights[0].ambient == glm::dvec3(0.2, 0.1, 0.0));
        CHECK(s.scene.lights[1] == two_lights().lights[1]);
    }
    for (Key down : {Key::down, Key::minus}) {
        ViewerState s = press(initial_state(two_lights(), 800), down).state;
        CHECK(s.scene.lights[0].ambient == glm::dvec3(0.0, 0.1, 0.0));
    }
}

TEST_CASE("ten presses from 0.0 give exactly 1.0, every step exactly on the grid", "[controller]") {
    ViewerState s = pressed(initial_state(two_lights(), 800), Key::c, 2);  // ambient B: 0.0
    REQUIRE(selected_value(s) == 0.0);
    for (int k = 1; k <= 10; ++k) {
        s = press(s, Key::up).state;
        INFO("after " << k << " presses");
        CHECK(selected_value(s) == k / 10.0);  // exact: no accumulated 0.1 + 0.1 + …
    }
    CHECK(selected_value(s) == 1.0);
}

TEST_CASE("a thousand up and down presses end exactly where they started", "[controller]") {
    ViewerState start = pressed(initial_state(two_lights(), 800), Key::c, 4);  // diffuse G: 0.8
    SECTION("alternating") {
        ViewerState s = start;
        for (int i = 0; i < 1000; ++i) s = press(s, i % 2 ? Key::up : Key::down).state;
        CHECK(selected_value(s) == 0.8);
    }
    SECTION("a seeded random walk matches an integer count of tenths") {
        std::mt19937 random(20261212);
        ViewerState s = start;
        int tenths = 8;
        for (int i = 0; i < 1000; ++i) {
            bool up = random() % 2;
            s = press(s, up ? Key::up : Key::down).state;
            tenths = std::clamp(tenths + (up ? 1 : -1), 0, 10);
            INFO("press " << i);
            REQUIRE(selected_value(s) == tenths / 10.0);
        }
    }
    SECTION("five hundred up, then five hundred down") {
        ViewerState s = start;
        s.scene.lights[0].diffuse.g = 0.0;
        for (int i = 0; i < 500; ++i) s = press(s, Key::up).state;
        CHECK(selected_value(s) == 1.0);
        for (int i = 0; i < 500; ++i) s = press(s, Key::down).state;
        CHECK(selected_value(s) == 0.0);
    }
}

TEST_CASE("colour values are clamped to [0, 1] and the line still prints", "[controller]") {
    ViewerState s = pressed(initial_state(two_lights(), 800), Key::c, 6);  // specular R: 1.0
    Update u = press(s, Key::up);
    CHECK(u.state.scene.lights[0].specular.r == 1.0);
    CHECK(only_line(u).find("specular 1.00 1.00 1.00") != std::string::npos);
    s = pressed(initial_state(two_lights(), 800), Key::c, 2);  // ambient B: 0.0
    CHECK(press(s, Key::down).state.scene.lights[0].ambient.b == 0.0);
    CHECK(held(s, Key::down).lines.empty());  // held at the limit: no line per repeat
    CHECK(held(s, Key::up).lines.size() == 1);
}

TEST_CASE("a value off the grid steps to the next grid value in the pressed direction", "[controller]") {
    CHECK(step_tenths(0.15, +1) == 0.2);
    CHECK(step_tenths(0.15, -1) == 0.1);
    CHECK(step_tenths(0.3, +1) == 0.4);
    CHECK(step_tenths(0.3, -1) == 0.2);
    CHECK(step_tenths(0.1 + 0.2, +1) == 0.4);  // 0.30000000000000004 counts as 0.3
    CHECK(step_tenths(0.99, +1) == 1.0);
    CHECK(step_tenths(0.01, -1) == 0.0);
}

TEST_CASE("a held key repeats the ± steps only", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    CHECK(held(s, Key::up).state.scene.lights[0].ambient.r == 0.2);
    CHECK(held(s, Key::minus).state.scene.lights[0].ambient.r == 0.0);
    for (Key key : {Key::tab, Key::c, Key::k, Key::n, Key::f, Key::g, Key::m, Key::o, Key::left_bracket,
                    Key::right_bracket, Key::l, Key::p, Key::s, Key::r, Key::h, Key::escape, Key::q}) {
        Update u = held(s, key);
        INFO("key " << static_cast<int>(key));
        CHECK(u.lines.empty());
        CHECK(u.effects.empty());
        CHECK(u.state.scene.object.tessellation == s.scene.object.tessellation);
        CHECK(u.state.component == s.component);
        CHECK(u.state.light == s.light);
        CHECK(u.state.help == s.help);
    }
}

TEST_CASE("Shift+Tab and Shift+C go backwards", "[controller]") {
    ViewerState s = initial_state(lights(3), 800);
    Update u = shifted(s, Key::tab);
    CHECK(u.state.light == 2);
    CHECK(u.lines.at(0) == "selected light 2");
    u = shifted(s, Key::c);
    CHECK(component_name(u.state.component) == "specular.B");
}

TEST_CASE("Tab says where the selected light is and its colours", "[controller]") {
    Update u = press(initial_state(two_lights(), 800), Key::tab);
    CHECK(u.lines == std::vector<std::string>{
                         "selected light 1", "light 1 at theta -90.0 phi 0.0 radius 10.00",
                         "light 1  ambient 0.00 0.00 0.10  diffuse 0.00 0.30 0.80  specular 1.00 1.00 1.00  "
                         "[ambient.R]",
                         "light 1  constant (a) 1  linear (b) 0.05  quadratic (c) 0.001  radius 10.00"});
}

TEST_CASE("a step at the end of the range says it is clamped", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    s.scene.lights[0].ambient.r = 1.0;
    CHECK(only_line(press(s, Key::up)) ==
          "light 0  ambient 1.00 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.R] "
          "(clamped: 1.00 is the top)");
    s.scene.lights[0].ambient.r = 0.0;
    CHECK(only_line(press(s, Key::down)) ==
          "light 0  ambient 0.00 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.R] "
          "(clamped: 0.00 is the bottom)");
    CHECK(held(s, Key::down).lines.empty());  // a held key says it once
    CHECK(only_line(press(s, Key::up)).find("clamped") == std::string::npos);
}

TEST_CASE("a held key that runs into the end of the range says it is clamped once, as a press there does",
          "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    s.scene.lights[0].ambient.r = 0.8;
    const std::string top =
        "light 0  ambient 1.00 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.R] "
        "(clamped: 1.00 is the top)";
    // Separate presses: each one at the top says so once.
    ViewerState at_top = pressed(s, Key::up, 2);
    CHECK(only_line(press(at_top, Key::up)) == top);
    // Held: the press, a repeat to 1.00, the repeat the top stops, then quiet repeats.
    Update u = press(s, Key::up);
    u = held(u.state, Key::up);
    CHECK(only_line(u).find("ambient 1.00") != std::string::npos);
    CHECK(u.lines[0].find("clamped") == std::string::npos);
    u = held(u.state, Key::up);
    CHECK(only_line(u) == top);
    for (int repeat = 0; repeat < 5; ++repeat) {
        u = held(u.state, Key::up);
        CHECK(u.lines.empty());
    }
    SECTION("the bottom alike, and a press after the held key says it again") {
        u = press(u.state, Key::down);
        for (int repeat = 0; repeat < 9; ++repeat) u = held(u.state, Key::down);
        CHECK(u.state.scene.lights[0].ambient.r == 0.0);
        u = held(u.state, Key::down);
        CHECK(only_line(u).find("(clamped: 0.00 is the bottom)") != std::string::npos);
        CHECK(held(u.state, Key::down).lines.empty());
        CHECK(only_line(press(u.state, Key::down)).find("(clamped: 0.00 is the bottom)") != std::string::npos);
    }
}

TEST_CASE("an unbound key says that H shows the keys and changes nothing", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    Update u = handle_event(s, KeyEvent{Key::other, false, false, "j"});
    CHECK(only_line(u) == "the key j does nothing here: H shows the keys");
    CHECK(u.state.scene == s.scene);
    CHECK(u.effects.empty());
    CHECK(only_line(handle_event(s, KeyEvent{Key::other})) == "that key does nothing here: H shows the keys");
    CHECK(handle_event(s, KeyEvent{Key::other, true}).lines.empty());  // its auto-repeat stays quiet
}

TEST_CASE("in sphere mode F says it does not apply and changes nothing", "[controller]") {
    ViewerState sphere = press(initial_state(two_lights(), 800), Key::o).state;
    Update u = press(sphere, Key::f);
    CHECK(only_line(u) ==
          "normals: the sphere's are exact (position / radius), nothing to fix; F changes the egg's");
    CHECK(u.state.scene == sphere.scene);
}

TEST_CASE("Tab with one light stays on it, with eight cycles through all, with none says so",
          "[controller]") {
    SECTION("one light") {
        Update u = press(initial_state(lights(1), 800), Key::tab);
        CHECK(u.state.light == 0);
        CHECK(u.lines.at(0) == "selected light 0 (the only light)");
    }
    SECTION("eight lights") {
        ViewerState s = initial_state(lights(8), 800);
        for (int i = 1; i <= 8; ++i) {
            Update u = press(s, Key::tab);
            s = u.state;
            CHECK(s.light == i % 8);
            REQUIRE(u.lines.size() == 4);
            CHECK(u.lines[0] == "selected light " + std::to_string(i % 8));
        }
    }
    SECTION("no lights") {
        ViewerState s = initial_state(lights(0), 800);
        CHECK(only_line(press(s, Key::tab)) == "no lights to select: the scene has none");
        CHECK(only_line(press(s, Key::up)) == "no lights in the scene: nothing to change");
        CHECK(only_line(press(s, Key::c)) == "selected ambient.G (the scene has no lights)");
        CHECK(window_title(s, 1.0) == "phonglab — no lights — 1.0 ms");
    }
}

TEST_CASE("± change the selected light, not light 0", "[controller]") {
    ViewerState s = pressed(initial_state(two_lights(), 800), Key::tab);
    s = pressed(s, Key::c, 5);  // diffuse B: 0.8
    Update u = press(s, Key::down);
    CHECK(u.state.scene.lights[1].diffuse == glm::dvec3(0.0, 0.3, 0.7));
    CHECK(u.state.scene.lights[0] == two_lights().lights[0]);
    CHECK(only_line(u).starts_with("light 1  "));
}

TEST_CASE("G cycles the shading rates fragment, vertex, surface and says so", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    Update vertex = press(s, Key::g);
    Update surface = press(vertex.state, Key::g);
    Update fragment = press(surface.state, Key::g);
    CHECK(only_line(vertex) == "shading: vertex");
    CHECK(only_line(surface) == "shading: surface");
    CHECK(only_line(fragment) == "shading: fragment");
    CHECK(surface.state.scene.lighting.shading == ShadingRate::surface);
    CHECK(fragment.state.scene == s.scene);
}

TEST_CASE("the switches N F G O L H flip and say so", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    struct Case {
        Key key;
        const char* first;
        const char* second;
    };
    for (Case c :
         {Case{Key::n, "normals: shown", "normals: hidden"}, Case{Key::f, "normals: raw", "normals: fixed"},
          Case{Key::o, "object: sphere", "object: egg"},
          Case{Key::l, "markers: hidden", "markers: shown"}, Case{Key::h, "help: shown", "help: hidden"}}) {
        Update once = press(s, c.key);
        Update twice = press(once.state, c.key);
        INFO(c.first);
        CHECK(only_line(once) == c.first);
        CHECK(only_line(twice) == c.second);
        CHECK(twice.state.scene.overlays.normals == s.scene.overlays.normals);
    }
    CHECK(press(s, Key::n).state.scene.overlays.normals);
    CHECK(press(s, Key::f).state.scene.object.normals == NormalMode::raw);
    CHECK(press(s, Key::g).state.scene.lighting.shading == ShadingRate::vertex);
    CHECK(press(s, Key::o).state.scene.object.shape == Shape::sphere);
    CHECK_FALSE(press(s, Key::l).state.scene.overlays.light_markers);
    CHECK(press(s, Key::h).state.help);
}

TEST_CASE("M switches the lighting model, and refuses fixed-function above shininess 128", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    Update u = press(s, Key::m);
    CHECK(only_line(u) == "model: fixed-function");
    CHECK(u.state.scene.lighting.model.model == LightingModel::fixed_function);
    CHECK(only_line(press(u.state, Key::m)) == "model: phong");

    s.scene.material.shininess = 128.0;  // GL's limit itself is allowed
    CHECK(press(s, Key::m).state.scene.lighting.model.model == LightingModel::fixed_function);
    s.scene.material.shininess = 200.0;
    u = press(s, Key::m);
    CHECK(u.state.scene.lighting.model.model == LightingModel::phong);
    CHECK(only_line(u) == "model: stays phong: shininess 200.0 is above fixed-function's limit of 128.0");
}

TEST_CASE("the bracket keys halve and double N, undo each other exactly and say the N drawn",
          "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    s.scene.object.tessellation = 26;
    Update u = press(s, Key::left_bracket);
    CHECK(u.state.scene.object.tessellation == 13);
    CHECK(only_line(u) == "tessellation: N = 13");
    CHECK(press(s, Key::right_bracket).state.scene.object.tessellation == 52);

    SECTION("odd N: down and back up come home (26 13 7 3, then 7 13 26)") {
        std::vector<int> seen;
        ViewerState t = s;
        for (Key key : {Key::left_bracket, Key::left_bracket, Key::left_bracket, Key::right_bracket,
                        Key::right_bracket, Key::right_bracket}) {
            t = press(t, key).state;
            seen.push_back(t.scene.object.tessellation);
        }
        CHECK(seen == std::vector<int>{13, 7, 3, 7, 13, 26});
    }
    SECTION("never an empty mesh: [ stops at N = 3 and says so") {
        ViewerState low = pressed(s, Key::left_bracket, 20);
        CHECK(low.scene.object.tessellation == 3);
        CHECK(build_egg_mesh(3, NormalMode::fixed).triangle_count() > 0);
        CHECK(build_egg_mesh(2, NormalMode::fixed).triangle_count() == 0);  // why the keys stop above it
        CHECK(only_line(press(low, Key::left_bracket)) ==
              "tessellation: N = 3 stays: the keys go no lower than 3 (at N = 2 the egg has no triangles)");
        CHECK(pressed(low, Key::right_bracket, 3).scene.object.tessellation == 26);
    }
    SECTION("nor past the largest N") {
        ViewerState high = pressed(s, Key::right_bracket, 20);
        CHECK(high.scene.object.tessellation == 1664);
        CHECK(only_line(press(high, Key::right_bracket)) ==
              "tessellation: N = 1664 stays: the next step, 3328, is above the limit 2048");
    }
    SECTION("the sphere keeps gluSphere's slices and stacks, and says so") {
        ViewerState sphere = press(s, Key::o).state;
        u = press(sphere, Key::right_bracket);
        CHECK(u.state.scene.object.slices == 10);
        CHECK(u.state.scene.object.stacks == 10);
        CHECK(u.state.scene.object.tessellation == 26);
        CHECK(only_line(u) ==
              "tessellation: the sphere keeps its 10 slices and 10 stacks; [ and ] change the egg");
    }
}

TEST_CASE("P, S, Esc and Q ask the viewer for their effect", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    CHECK(press(s, Key::p).effects == std::vector{Effect::save_screenshot});
    CHECK(press(s, Key::s).effects == std::vector{Effect::save_scene});
    CHECK(press(s, Key::escape).effects == std::vector{Effect::quit});
    CHECK(press(s, Key::q).effects == std::vector{Effect::quit});
    CHECK(press(s, Key::p).lines.empty());  // the viewer says what it saved, once it has
}

TEST_CASE("A cycles the samples per pixel the context offers, Shift+A backwards, and says so",
          "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    SECTION("with only 1 offered, A says so and changes nothing") {
        Update u = press(s, Key::a);
        CHECK(only_line(u) == "samples: this GL context offers only 1 per pixel");
        CHECK(u.state.scene == s.scene);
    }
    SECTION("round the offered counts, forwards and back") {
        s.offered_samples = {1, 2, 4, 8};
        std::vector<int> seen;
        for (int i = 0; i < 5; ++i) {
            Update u = press(s, Key::a);
            s = u.state;
            seen.push_back(s.scene.samples);
            CHECK(only_line(u) ==
                  (s.scene.samples == 1
                       ? std::string("samples: 1 per pixel (no antialiasing)")
                       : "samples: " + std::to_string(s.scene.samples) + " per pixel (multisampled)"));
        }
        CHECK(seen == std::vector{2, 4, 8, 1, 2});
        s = shifted(s, Key::a).state;
        CHECK(s.scene.samples == 1);
        s = shifted(s, Key::a).state;
        CHECK(s.scene.samples == 8);
        CHECK(help_text(s, {42}).status[6] == "shading fragment  model phong  samples 8");
    }
    SECTION("a held A does not race round the ring") {
        s.offered_samples = {1, 4};
        CHECK(held(s, Key::a).state.scene.samples == 1);
    }
}

TEST_CASE("R goes back to the scene the viewer started with", "[controller]") {
    ViewerState start = initial_state(two_lights(), 800);
    ViewerState s = start;
    s.offered_samples = {1, 4};
    for (Key key : {Key::up, Key::n, Key::f, Key::g, Key::m, Key::o, Key::left_bracket, Key::l, Key::a})
        s = press(s, key).state;
    REQUIRE(s.scene.samples == 4);
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {0.0, 0.0}}).state;
    s = handle_event(s, CursorEvent{{100.0, 30.0}}).state;
    s = handle_event(s, ButtonEvent{MouseButton::right, false, {100.0, 30.0}}).state;
    s = handle_event(s, ScrollEvent{3.0}).state;
    REQUIRE_FALSE(s.scene.camera.eye == start.scene.camera.eye);

    s = pressed(pressed(s, Key::tab), Key::c, 4);
    REQUIRE(s.light == 1);

    Update u = press(s, Key::r);
    CHECK(only_line(u) ==
          "reset: the scene as it was loaded (lights, colours, camera, object, switches); "
          "selected light 0, ambient.R");
    CHECK(u.state.scene == start.scene);
    CHECK(u.state.camera == start.camera);
    CHECK(u.state.light == 0);
    CHECK(u.state.component == 0);
    CHECK(u.state.steps == TessellationSteps{});
    CHECK(only_line(press(initial_state(lights(0), 800, "empty.json"), Key::r)) ==
          "reset: empty.json as it was loaded (lights, colours, camera, object, switches); no lights to "
          "select");
}

// Light 1 (θ −90°, at (0, 0, −10)) is behind the egg from a camera at (0, 0, 30).
ViewerState seen_from_the_front(int width, int height) {
    ViewerState s = initial_state(two_lights(), width);
    s = handle_event(s, ResizeEvent{width, height}).state;
    s.scene.camera.eye = {0.0, 0.0, 30.0};
    return s;
}

glm::dvec2 marker_of(const ViewerState& s, int light) {
    return light_on_window({s.scene.camera, {s.window_width, s.window_height}}, s.scene.lights[light].orbit)
        .value();
}

TEST_CASE("a left drag puts the selected light under the cursor on its side of the orbit", "[controller]") {
    ViewerState s = pressed(seen_from_the_front(640, 480), Key::tab);
    glm::dvec2 start = marker_of(s, 1);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, start}).state;
    CHECK(s.drag == Drag::light);
    CHECK(s.grab.far_side);
    for (glm::dvec2 step : {glm::dvec2(30.0, 0.0), glm::dvec2(30.0, -45.0), glm::dvec2(-10.0, 60.0)}) {
        s = handle_event(s, CursorEvent{start + step}).state;
        CHECK(glm::length(marker_of(s, 1) - (start + step)) < 0.01);
        CHECK(s.scene.lights[1].orbit.radius == 10.0);
    }
    CHECK(s.scene.lights[0] == two_lights().lights[0]);
    CHECK(s.scene.camera.eye == glm::dvec3(0.0, 0.0, 30.0));

    Update released = handle_event(s, ButtonEvent{MouseButton::left, false, start});
    const Orbit& at = released.state.scene.lights[1].orbit;
    char expected[64];
    std::snprintf(expected, sizeof expected, "light 1 at theta %.1f phi %.1f", at.theta_deg, at.phi_deg);
    CHECK(only_line(released) == expected);
    CHECK(released.state.drag == Drag::none);
    s = handle_event(released.state, CursorEvent{{300.0, 300.0}}).state;
    CHECK(s.scene.lights[1].orbit == at);  // no button: the cursor moves nothing
}

TEST_CASE("up is up: a light beside the egg climbs as the mouse goes up", "[controller]") {
    ViewerState s = seen_from_the_front(800, 800);
    s.scene.camera.eye = {0.0, 0.0, 20.0};  // the default scene's camera
    s.scene.lights[0].orbit = {10.0, 60.0,
                               0.0};  // beside the egg, where turning about the right axis stalled
    glm::dvec2 start = marker_of(s, 0);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, start}).state;
    double phi = 0.0;
    for (int up = 20; up <= 120; up += 20) {
        s = handle_event(s, CursorEvent{start - glm::dvec2(0.0, up)}).state;
        CHECK(s.scene.lights[0].orbit.phi_deg > phi);
        phi = s.scene.lights[0].orbit.phi_deg;
        CHECK(marker_of(s, 0).y == Approx(start.y - up).margin(0.01));
        CHECK(marker_of(s, 0).x == Approx(start.x).margin(0.01));
    }
}

TEST_CASE("a light drag says where the light is every few degrees and once at the end", "[controller]") {
    ViewerState s = seen_from_the_front(800, 800);
    s.scene.lights[0].orbit = {10.0, 60.0, 20.0};
    glm::dvec2 start = marker_of(s, 0);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, start}).state;
    std::vector<std::string> lines;
    for (int k = 1; k <= 100; ++k) {
        Update u = handle_event(s, CursorEvent{start + glm::dvec2(-k, -k)});
        lines.insert(lines.end(), u.lines.begin(), u.lines.end());
        s = u.state;
    }
    REQUIRE(lines.size() >= 2);
    CHECK(lines.size() <= 12);  // not a line a pixel
    for (const std::string& line : lines)
        CHECK_THAT(line, Catch::Matchers::StartsWith("light 0 moving: theta "));
    Orbit said = s.said_orbit;
    CHECK(std::abs(said.theta_deg - s.scene.lights[0].orbit.theta_deg) < kLiveStepDeg);
    CHECK(std::abs(said.phi_deg - s.scene.lights[0].orbit.phi_deg) < kLiveStepDeg);
}

TEST_CASE("pix2angle follows the window width", "[controller]") {
    ViewerState s = seen_from_the_front(360, 360);
    s = handle_event(s, ResizeEvent{720, 500}).state;
    CHECK(s.window_width == 720);
    double theta = s.camera.theta_deg;
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {0.0, 0.0}}).state;
    s = handle_event(s, CursorEvent{{90.0, 0.0}}).state;
    CHECK(s.camera.theta_deg == Approx(theta + 45.0).margin(1e-9));  // 90 px · 0.5°

    s = handle_event(s, ResizeEvent{0, 0}).state;  // minimised: pix2angle 0, nothing moves
    s = handle_event(s, CursorEvent{{500.0, 500.0}}).state;
    CHECK(s.camera.theta_deg == Approx(theta + 45.0).margin(1e-9));
}

TEST_CASE("a right drag orbits the camera, and the lights stay put in the world", "[controller]") {
    ViewerState s = initial_state(two_lights(), 360);
    CHECK(s.camera.theta_deg == 90.0);  // the default eye (0, 0, 10)
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {10.0, 10.0}}).state;
    CHECK(s.drag == Drag::camera);
    s = handle_event(s, CursorEvent{{100.0, 40.0}}).state;
    CHECK(s.camera.theta_deg == -180.0);  // 90 + 90, wrapped into [−180, 180)
    CHECK(s.camera.phi_deg == 30.0);
    Camera expected = orbit_camera(two_lights().camera, {10.0, -180.0, 30.0});
    CHECK(s.scene.camera.eye == expected.eye);
    CHECK(s.scene.camera.up == expected.up);
    CHECK(s.scene.lights == two_lights().lights);

    Update released = handle_event(s, ButtonEvent{MouseButton::right, false, {100.0, 40.0}});
    CHECK(only_line(released) == "camera at theta -180.0 phi 30.0 distance 10.00");
}

TEST_CASE("upside down, a right drag still turns the scene with the mouse", "[controller]") {
    for (double phi : {0.0, 60.0, 150.0, 180.0, -120.0}) {
        ViewerState s = initial_state(two_lights(), 360);
        s = handle_event(s, ButtonEvent{MouseButton::right, true, {0.0, 0.0}}).state;
        s = handle_event(s, CursorEvent{{0.0, phi}}).state;
        INFO("camera phi " << s.camera.phi_deg);
        double theta = s.camera.theta_deg;
        glm::dvec3 near_point = 0.5 * s.scene.camera.eye;  // in the middle of the view, in front of the egg
        s = handle_event(s, CursorEvent{{10.0, phi}}).state;
        bool upright = std::cos(glm::radians(phi)) > 0.0;
        CHECK(s.camera.theta_deg == wrap_degrees(theta + (upright ? 10.0 : -10.0)));
        glm::dvec4 seen = view_matrix(s.scene.camera) * glm::dvec4(near_point, 1.0);
        CHECK(seen.x > 0.0);  // it went right on screen, with the mouse
    }
}

TEST_CASE("over the pole the camera's up turns over with the sign of cos φ", "[controller]") {
    ViewerState s = initial_state(two_lights(), 360);
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {0.0, 0.0}}).state;
    s = handle_event(s, CursorEvent{{0.0, 120.0}}).state;  // φ = 120°
    CHECK(s.camera.phi_deg == 120.0);
    CHECK(s.scene.camera.up.y < 0.0);
    CHECK(camera_problem(s.scene.camera) == nullptr);
    s = handle_event(s, CursorEvent{{0.0, 90.0}}).state;  // φ = 90° exactly: still a valid view
    CHECK(camera_problem(s.scene.camera) == nullptr);
}

TEST_CASE("one drag at a time: the second button neither steals nor ends it", "[controller]") {
    ViewerState s = initial_state(two_lights(), 360);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, {0.0, 0.0}}).state;
    s = handle_event(s, ButtonEvent{MouseButton::right, true, {0.0, 0.0}}).state;
    CHECK(s.drag == Drag::light);
    Update u = handle_event(s, ButtonEvent{MouseButton::right, false, {0.0, 0.0}});
    CHECK(u.state.drag == Drag::light);
    CHECK(u.lines.empty());
}

TEST_CASE("scroll changes the camera distance within its limits", "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    Update u = handle_event(s, ScrollEvent{1.0});
    CHECK(u.state.camera.radius == Approx(9.0).epsilon(1e-12));
    CHECK(glm::length(u.state.scene.camera.eye) == Approx(9.0).epsilon(1e-12));
    CHECK(only_line(u) == "camera distance 9.00");
    CHECK(handle_event(s, ScrollEvent{-1.0}).state.camera.radius == Approx(10.0 / 0.9).epsilon(1e-12));

    ViewerState near = s, far = s;
    for (int i = 0; i < 100; ++i) {
        near = handle_event(near, ScrollEvent{1.0}).state;
        far = handle_event(far, ScrollEvent{-1.0}).state;
    }
    CHECK(far.camera.radius == kMaxCameraDistance);
    CHECK(camera_problem(near.scene.camera) == nullptr);
    // Scrolled all the way in, the eye stays outside the egg with the near plane clear of it — and
    // close: within 1 % of the near plane's reach beyond that.
    double near_reach = near_plane_reach(near.scene.camera, 1.0);
    double gap = distance_to_object(near.scene.object, near.scene.camera.eye);
    CHECK(gap >= near_reach);
    CHECK(gap <= 1.02 * near_reach + 1e-6);

    SECTION("at a limit, the notch that reaches it says so and the next ones stay quiet") {
        ViewerState t = s;
        t.camera.radius = kMaxCameraDistance * 0.95;
        Update reach = handle_event(t, ScrollEvent{-1.0});
        char expected[64];
        std::snprintf(expected, sizeof expected, "camera distance %.2f (the limit)", kMaxCameraDistance);
        CHECK(only_line(reach) == expected);
        CHECK(handle_event(reach.state, ScrollEvent{-1.0}).lines.empty());
    }
    SECTION("sideways scrolling moves nothing and says nothing") {
        Update sideways = handle_event(s, ScrollEvent{0.0, 1.0});
        CHECK(sideways.lines.empty());
        CHECK(sideways.state.camera == s.camera);
    }
}

TEST_CASE("scrolling in stops outside the object, from every side and for every sphere radius",
          "[controller]") {
    for (Shape shape : {Shape::egg, Shape::sphere}) {
        for (double radius : {0.01, 3.0, 50.0, 999.0}) {
            for (double phi : {-90.0, -60.0, 0.0, 45.0, 90.0}) {
                Scene scene = two_lights();
                scene.object.shape = shape;
                scene.object.radius = radius;
                scene.camera.eye = 2000.0 * orbit_offset(Orbit{1.0, 30.0, phi});
                scene.camera.far = 5000.0;
                ViewerState s = initial_state(scene, 800);
                for (int i = 0; i < 200; ++i) s = handle_event(s, ScrollEvent{1.0}).state;
                CAPTURE(shape == Shape::sphere, radius, phi, s.camera.radius);
                CHECK(distance_to_object(s.scene.object, s.scene.camera.eye) >=
                      near_plane_reach(s.scene.camera, 1.0));
                CHECK_FALSE(camera_inside_object(s.scene));
                if (shape == Shape::egg) break;  // the egg has no radius
            }
        }
    }
}

TEST_CASE(
    "the title shows the frame time and the help the selection with its angles and values and the object and "
    "N",
    "[controller]") {
    ViewerState s = pressed(pressed(initial_state(two_lights(), 800), Key::tab), Key::c, 4);
    CHECK(window_title(s, 2.345) == "phonglab — light 1 diffuse.G — 2.3 ms");
    HelpText help = help_text(s, {42});
    CHECK(help.status ==
          std::vector<std::string>{"light 1 of 2, diffuse.G selected",
                                   "theta -90.0  phi 0.0  radius 10.00  far side",
                                   "ambient   0.00   0.00   0.10 ", "diffuse   0.00  [0.30]  0.80 ",
                                   "specular  1.00   1.00   1.00 ", "egg  N = 42 (auto)  normals fixed",
                                   "shading fragment  model phong  samples 1"});
    std::string keys;
    for (const std::string& line : help.keys) keys += line + "\n";
    for (const char* key :
         {"Tab", "C ", "K ", "Up =", "Down -", "N ", "F ", "G ",    "M ",        "O ",         "[ ",    "] ",
          "L ",  "A ", "P ",   "S ",     "R ", "H ", "Esc Q", "left drag", "right drag", "scroll"}) {
        INFO(key);
        CHECK(keys.find(key) != std::string::npos);
    }
    CHECK(help.short_keys.size() < help.keys.size() / 2);

    SECTION("the sphere's own settings, not the egg's") {
        help = help_text(press(s, Key::o).state, {42});
        CHECK(help.status[5] == "sphere  r 3.00  slices 10  stacks 10");
    }
    SECTION("a fixed N is shown as it is, and no lights are explained") {
        s.scene.object.tessellation = 13;
        CHECK(help_text(s, {13}).status[5] == "egg  N = 13  normals fixed");
        ViewerState none = initial_state(lights(0), 800);
        CHECK(help_text(none, {42}).status[0] == "no lights: the object gets no light");
        CHECK(no_lights_hint(none) ==
              "no lights: the object gets no light\nand stays black (the scene file adds them)");
        CHECK(no_lights_hint(s).empty());
    }
}

TEST_CASE("the bracket keys turn auto tessellation into the N it resolves to, halved or doubled",
          "[controller]") {
    ViewerState s = initial_state(two_lights(), 800);
    REQUIRE(s.scene.object.tessellation == kAutoTessellation);
    int resolved = resolved_object(s.scene, 800, 800).tessellation;
    Update u = press(s, Key::right_bracket);
    CHECK(u.state.scene.object.tessellation == 2 * resolved);
    CHECK(only_line(u) == "tessellation: N = " + std::to_string(2 * resolved));
    CHECK(press(u.state, Key::r).state.scene.object.tessellation == kAutoTessellation);  // reset: auto again
    Update back = press(u.state, Key::left_bracket);  // ] then [: auto again, and its N said
    CHECK(back.state.scene.object.tessellation == kAutoTessellation);
    CHECK(only_line(back) == "tessellation: auto, N = " + std::to_string(resolved) + " at 800x800");
}

TEST_CASE("dragged angles are rounded to a billionth of a degree so that a saved scene reads as said",
          "[controller]") {
    ViewerState s = seen_from_the_front(800, 800);
    glm::dvec2 start = marker_of(s, 0);
    s = handle_event(s, ButtonEvent{MouseButton::left, true, start}).state;
    for (int k = 1; k <= 40; ++k) s = handle_event(s, CursorEvent{start + glm::dvec2(k, 0.3 * k)}).state;
    const Orbit& orbit = s.scene.lights[0].orbit;
    CHECK(std::round(orbit.theta_deg * 1e9) / 1e9 == orbit.theta_deg);
    CHECK(std::round(orbit.phi_deg * 1e9) / 1e9 == orbit.phi_deg);
}

}  // namespace phonglab::app
