// The panel's values (panel_model.h): each change from the panel leaves the scene and prints the
// line that the key for it does, its values are the scene file's keys, it keeps the scene file's
// limits, and it marks what a scene file left out as the default.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "catch_compat.h"

#include "key_presses.h"

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::app {
namespace {

using namespace key_presses;

ViewerState started() {
    ViewerState s = initial_state(default_scene(), 800);
    s.offered_samples = {1, 4};
    return s;
}

const PanelValue& value_of(const std::vector<PanelValue>& values, const std::string& id) {
    auto at = std::ranges::find(values, id, &PanelValue::id);
    REQUIRE(at != values.end());
    return *at;
}

// The panel's change of `id` to what `after` holds there, from `before`.
Update panel_change(const ViewerState& before, const ViewerState& after, const std::string& id) {
    return handle_event(before, PanelEvent{value_of(panel_values(after), id).value, id});
}

}  // namespace

TEST_CASE("a change in the panel leaves the scene and prints the lines that its key does", "[controller]") {
    struct Case {
        const char* id;
        std::vector<Key> keys;  // the last one changes the value; those before it select it
    };
    const Case cases[] = {
        {"/lights/0/diffuse", {Key::c, Key::c, Key::c, Key::c, Key::up}},  // diffuse.G up a tenth
        {"/lights/0/specular", {Key::c, Key::c, Key::c, Key::c, Key::c, Key::c, Key::c, Key::down}},
        {"/lights/0/attenuation/linear", {Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k,
                                          Key::k, Key::k, Key::k, Key::down}},  // b: the twelfth K
        {"/material/shininess", {Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::k, Key::up}},
        {"/material/diffuse", {Key::k, Key::k, Key::k, Key::k, Key::down}},  // k_d.R
        {"/lighting/shading", {Key::g}},
        {"/lighting/model", {Key::m}},
        {"/object/shape", {Key::o}},
        {"/object/normals", {Key::f}},
        {"/overlays/normals", {Key::n}},
        {"/overlays/light_markers", {Key::l}},
        {"/samples", {Key::a}},
        {"viewer/term", {Key::t}},
        {"viewer/ray_cast", {Key::x}},
        {"viewer/light", {Key::tab}},
    };
    for (const Case& c : cases) {
        CAPTURE(c.id);
        ViewerState selected = started();
        for (std::size_t i = 0; i + 1 < c.keys.size(); ++i) selected = press(selected, c.keys[i]).state;
        Update by_key = press(selected, c.keys.back());
        REQUIRE(!(by_key.state.scene == selected.scene && by_key.state.light == selected.light &&
                  by_key.state.ray_cast == selected.ray_cast));  // the key changed something
        // From the state before the selecting keys: the panel selects what it changes itself.
        Update by_panel = panel_change(started(), by_key.state, c.id);
        CHECK(by_panel.state.scene == by_key.state.scene);
        CHECK(by_panel.state.light == by_key.state.light);
        CHECK(by_panel.state.ray_cast == by_key.state.ray_cast);
        CHECK(by_panel.lines == by_key.lines);
    }
}

TEST_CASE("the panel keeps the scene file's limits and says so as the keys do", "[controller]") {
    ViewerState s = started();
    Update below = handle_event(s, PanelEvent{{-1, 0, 0}, "/lights/0/attenuation/linear"});
    CHECK(below.state.scene.lights[0].attenuation.linear == 0.0);
    CHECK(only_line(below) == "light 0  constant (a) 1  linear (b) 0  quadratic (c) 0.001  radius 10.00  [attenuation.linear] (clamped: 0 is the bottom)");
    Update tiny = handle_event(s, PanelEvent{{4e-7, 0, 0}, "/lights/0/attenuation/linear"});
    CHECK(tiny.state.scene.lights[0].attenuation.linear == 0.0);

    s.scene.lights[0].attenuation = {0.0, 0.0, 0.5};
    Update none = handle_event(s, PanelEvent{{0, 0, 0}, "/lights/0/attenuation/quadratic"});
    CHECK(none.state.scene.lights[0].attenuation.quadratic == 0.5);
    CHECK(only_line(none).ends_with("(clamped: constant, linear and quadratic cannot all be 0 (the light would be infinitely bright))"));

    Update bright = handle_event(started(), PanelEvent{{1.4, -0.2, 0.5}, "/lights/0/diffuse"});
    CHECK(bright.state.scene.lights[0].diffuse == glm::dvec3(1.0, 0.0, 0.5));

    ViewerState fixed = press(started(), Key::m).state;  // fixed-function: n at most 128
    Update shiny = handle_event(fixed, PanelEvent{{500, 0, 0}, "/material/shininess"});
    CHECK(shiny.state.scene.material.shininess == 128.0);
    CHECK(only_line(shiny).ends_with("(clamped: 128 is the fixed-function model's top)"));
    CHECK(scene_problem(shiny.state.scene).empty());

    // A float slider's value keeps the six digits a float holds, not its binary tail.
    Update angle = handle_event(started(), PanelEvent{{double(60.123f), 0, 0}, "/lights/0/orbit/theta_deg"});
    CHECK(angle.state.scene.lights[0].orbit.theta_deg == 60.123);
    CHECK(double(60.123f) != 60.123);

    Update unknown = handle_event(started(), PanelEvent{{1, 0, 0}, "/material/glow"});
    CHECK(unknown.state.scene == started().scene);
    CHECK(only_line(unknown) == "the panel's /material/glow is not a value of the scene");
}

TEST_CASE("the panel's values are the scene file's keys, or the viewer's own named as such", "[controller]") {
    for (Shape shape : {Shape::egg, Shape::sphere}) {
        ViewerState s = started();
        s.scene.object.shape = shape;
        std::vector<std::string> keys = scene_file_pointers(scene_to_json(s.scene));
        std::vector<PanelValue> values = panel_values(s);
        CHECK(values.size() >= 30);
        for (const PanelValue& v : values) {
            CAPTURE(v.id);
            if (v.id.starts_with("viewer/")) continue;
            bool a_key = std::ranges::any_of(keys, [&](const std::string& k) {
                return k == v.id || (k.starts_with(v.id) && k[v.id.size()] == '/');
            });
            CHECK(a_key);
            CHECK_FALSE(v.filled_in);  // the default scene: nothing was left out of a file
        }
    }
}

TEST_CASE("the panel lists the values of tests/app/viewer/panel_values.txt, as the page's does", "[controller]") {
    std::ifstream file(PHONGLAB_PANEL_VALUES);
    REQUIRE(file);
    std::vector<std::string> expected, listed;
    for (std::string line; std::getline(file, line);)
        if (!line.empty() && line[0] != '#') expected.push_back(line);
    for (const PanelValue& v : panel_values(started())) listed.push_back(v.id + "\t" + v.label);
    CHECK(listed == expected);
}

TEST_CASE("a value the scene file left out shows as the default, until it is changed", "[controller]") {
    const char* text = R"({"lights": [{"diffuse": [0, 0, 1]}], "material": {"shininess": 50}})";
    ViewerState s = initial_state(parse_scene(text, "test"), 800);
    s.file_pointers = scene_file_pointers(text);
    std::vector<PanelValue> values = panel_values(s);
    CHECK(value_of(values, "/lights/0/ambient").filled_in);
    CHECK_FALSE(value_of(values, "/lights/0/diffuse").filled_in);
    CHECK_FALSE(value_of(values, "/material/shininess").filled_in);
    CHECK(value_of(values, "/material/diffuse").filled_in);
    CHECK_FALSE(value_of(values, "viewer/ray_cast").filled_in);

    ViewerState changed = handle_event(s, PanelEvent{{0.3, 0.3, 0.0}, "/lights/0/ambient"}).state;
    CHECK_FALSE(value_of(panel_values(changed), "/lights/0/ambient").filled_in);
}

TEST_CASE("E hides and shows the panel, and the help names it", "[controller]") {
    ViewerState s = started();
    REQUIRE(s.panel);
    Update hidden = press(s, Key::e);
    CHECK_FALSE(hidden.state.panel);
    CHECK(only_line(hidden) == "panel: hidden");
    CHECK(press(hidden.state, Key::e).state.panel);
    std::vector<std::string> keys = key_lines(false);
    CHECK(std::ranges::find(keys, "E  the panel of values on/off") != keys.end());
}

}  // namespace phonglab::app
