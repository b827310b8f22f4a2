#include "phonglab/app/viewer/controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "app/viewer/controller_support.h"
#include "app/viewer/pointer_events.h"
#include "app/viewer/coefficient_keys.h"
#include "app/viewer/panel_events.h"
#include "app/viewer/scene_settings.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

using Action = void (*)(Update&, bool shift);

double& component_value(SceneLight& light, int component) {
    glm::dvec3* colours[] = {&light.ambient, &light.diffuse, &light.specular};
    return (*colours[component / 3])[component % 3];
}

void step_colour(Update& u, int steps) {
    SceneLight* light = selected_light(u.state);
    if (!light) return say(u, "no lights in the scene: nothing to change");
    double& value = component_value(*light, u.state.component);
    double before = value;
    value = step_tenths(value, steps);
    if (value != before) return say(u, colour_line(u.state));
    say(u, colour_line(u.state) +
               (steps > 0 ? " (clamped: 1.00 is the top)" : " (clamped: 0.00 is the bottom)"));
}

// The line that shows a coefficient: the material's, or the selected light's a, b, c and radius.
std::string coefficient_line(const ViewerState& s) {
    return s.coefficient <= kShininessCoefficient ? material_line(s.scene, s.coefficient)
                                                  : attenuation_line(s.scene, s.light, s.coefficient);
}

void tune_coefficient(Update& u, int steps) {
    ViewerState& s = u.state;
    if (s.coefficient > kShininessCoefficient && !selected_light(s))
        return say(u, "no lights in the scene: " + coefficient_name(s.coefficient) + " belongs to a light");
    Step step = step_coefficient(s.scene, s.light, s.coefficient, steps);
    coefficient_value(s.scene, s.light, s.coefficient) = step.value;
    say(u, coefficient_line(s) + (step.clamp.empty() ? "" : " (" + step.clamp + ")"));
}

void step_selected(Update& u, int steps) {
    u.state.tuning_coefficient ? tune_coefficient(u, steps) : step_colour(u, steps);
}

// Shift goes backwards: Shift+Tab the previous light, Shift+C the previous component, Shift+K the
// previous coefficient.
void next_light(Update& u, bool backwards) {
    int count = static_cast<int>(u.state.scene.lights.size());
    if (count == 0) return say(u, "no lights to select: the scene has none");
    select_light(u, (u.state.light + (backwards ? count - 1 : 1)) % count);
}

// C after K goes back to the colour component it had; after that it steps round the nine.
void next_component(Update& u, bool backwards) {
    if (u.state.tuning_coefficient)
        u.state.tuning_coefficient = false;
    else
        u.state.component = (u.state.component + (backwards ? kComponentCount - 1 : 1)) % kComponentCount;
    if (selected_light(u.state)) return say(u, colour_line(u.state));
    say(u, "selected " + component_name(u.state.component) + " (the scene has no lights)");
}

// K selects the coefficient it had (first k_a.R); after that it steps round k_a, k_d, k_s, n, a, b,
// c and the radius.
void next_coefficient(Update& u, bool backwards) {
    ViewerState& s = u.state;
    if (!s.tuning_coefficient)
        s.tuning_coefficient = true;
    else
        s.coefficient = (s.coefficient + (backwards ? kCoefficientCount - 1 : 1)) % kCoefficientCount;
    if (s.coefficient <= kShininessCoefficient || selected_light(s)) return say(u, coefficient_line(s));
    say(u, "selected " + coefficient_name(s.coefficient) + " (the scene has no lights)");
}

// The toggles: each key sets the next value (scene_settings.h says it).
void toggle_normals(Update& u) { set_normal_lines(u, !u.state.scene.overlays.normals); }
void toggle_fixed(Update& u) {
    set_normal_mode(u, u.state.scene.object.normals == NormalMode::fixed ? NormalMode::raw : NormalMode::fixed);
}
// fragment → vertex → surface → fragment: the lab's two rates first, as G always cycled them
void toggle_shading(Update& u) {
    ShadingRate rate = u.state.scene.lighting.shading;
    set_shading(u, rate == ShadingRate::fragment ? ShadingRate::vertex
                   : rate == ShadingRate::vertex ? ShadingRate::surface
                                                 : ShadingRate::fragment);
}
void toggle_model(Update& u) {
    set_model(u, u.state.scene.lighting.model.model == LightingModel::phong ? LightingModel::fixed_function
                                                                          : LightingModel::phong);
}
void toggle_shape(Update& u) { set_shape(u, u.state.scene.object.shape == Shape::egg ? Shape::sphere : Shape::egg); }

// The egg's N one step down (−1) or up (+1) the ladder of TessellationSteps, never to an empty mesh
// or past kMaxTessellation; the line gives the N drawn. The sphere keeps the slices and stacks of its
// scene: they are gluSphere's parameters, which the lab's sample fixes.
void step_tessellation(Update& u, int direction) {
    ViewerState& s = u.state;
    ObjectSettings& object = s.scene.object;
    if (object.shape == Shape::sphere)
        return say(u, "tessellation: the sphere keeps its " + std::to_string(object.slices) + " slices and " +
                          std::to_string(object.stacks) + " stacks; [ and ] change the egg");
    auto drawn_n = [&s] { return resolved_object(s.scene, s.window_width, s.window_height).tessellation; };
    if (s.steps.level == 0) s.steps = {0, object.tessellation, drawn_n()};
    int level = s.steps.level + direction;
    int n = static_cast<int>(std::lround(std::ldexp(s.steps.anchor_n, level)));
    if (n < kMinKeyTessellation)
        return say(u, "tessellation: N = " + std::to_string(drawn_n()) +
                          " stays: the keys go no lower than " + std::to_string(kMinKeyTessellation) +
                          " (at N = 2 the egg has no triangles)");
    if (n > kMaxTessellation)
        return say(u, "tessellation: N = " + std::to_string(drawn_n()) + " stays: the next step, " +
                          std::to_string(n) + ", is above the limit " + std::to_string(kMaxTessellation));
    s.steps.level = level;
    object.tessellation = level == 0 ? s.steps.anchor_setting : n;
    if (object.tessellation == kAutoTessellation)
        return say(u, "tessellation: auto, N = " + std::to_string(drawn_n()) + " at " +
                          std::to_string(s.window_width) + "x" + std::to_string(s.window_height));
    say(u, "tessellation: N = " + std::to_string(n));
}

void toggle_ray_cast(Update& u) { set_ray_cast(u, !u.state.ray_cast); }
void toggle_markers(Update& u) { set_markers(u, !u.state.scene.overlays.light_markers); }

// The next count of samples per pixel the GL context offers (Shift: the previous), round the ring.
void next_samples(Update& u, bool backwards) {
    const std::vector<int>& offered = u.state.offered_samples;
    int samples = u.state.scene.samples;
    if (offered.size() < 2)
        return say(u, "samples: this GL context offers only " + std::to_string(samples) + " per pixel");
    auto at = std::find(offered.begin(), offered.end(), samples);
    std::size_t index = at == offered.end() ? 0 : static_cast<std::size_t>(at - offered.begin());
    index = (index + (backwards ? offered.size() - 1 : 1)) % offered.size();
    set_samples(u, offered[index]);
}

// The next term view (Shift: the previous), round the ring colour, ambient, diffuse, specular,
// attenuation, N·L, each at its default scale; the line says what is drawn and at what scale.
void next_term(Update& u, bool backwards) {
    constexpr int kViews = 6;
    int term = static_cast<int>(u.state.scene.lighting.model.term);
    set_term(u, static_cast<LightingTerm>((term + (backwards ? kViews - 1 : 1)) % kViews));
}

void toggle_help(Update& u) { set_help(u, !u.state.help); }
void toggle_panel(Update& u) { set_panel(u, !u.state.panel); }

void reset(Update& u) {
    ViewerState& s = u.state;
    s.scene = s.start_scene;
    s.camera = camera_orbit(s.scene.camera);
    s.drag = Drag::none;
    s.steps = {};
    s.light = 0;
    s.component = 0;
    s.tuning_coefficient = false;
    s.coefficient = 0;
    say(u, "reset: " + s.scene_name + " as it was loaded (lights, colours, camera, object, switches); " +
               (s.scene.lights.empty() ? "no lights to select" : "selected light 0, ambient.R"));
}

struct Binding {
    std::array<Key, 2> keys;  // the second repeats the first where one key suffices
    const char* label;
    const char* what;
    const char* brief;  // for the short key list of a small window
    bool repeats;       // acts on the window system's auto-repeat too
    Action act;
};

// clang-format off
void raise(Update& u, bool) { step_selected(u, +1); }
void lower(Update& u, bool) { step_selected(u, -1); }
void coarser(Update& u, bool) { step_tessellation(u, -1); }
void finer(Update& u, bool) { step_tessellation(u, +1); }
void ask_screenshot(Update& u, bool) { u.effects.push_back(Effect::save_screenshot); }
void ask_save_scene(Update& u, bool) { u.effects.push_back(Effect::save_scene); }
void ask_quit(Update& u, bool) { u.effects.push_back(Effect::quit); }
void ask_inspect(Update& u, bool) { u.effects.push_back(Effect::inspect_pixel); }
template <void (*toggle)(Update&)> void plain(Update& u, bool) { toggle(u); }

const Binding kBindings[] = {
    {{Key::tab, Key::tab},                     "Tab",    "next light (Shift: previous)",     "Tab light",   false, next_light},
    {{Key::c, Key::c},                         "C",      "next component (Shift: previous)", "C colour",    false, next_component},
    {{Key::k, Key::k},                         "K",      "next coefficient (Shift: back)",   "K coeff.",    false, next_coefficient},
    {{Key::up, Key::equal},                    "Up =",   "selected value up (colours + 0.1)", "Up +",       true,  raise},
    {{Key::down, Key::minus},                  "Down -", "selected value down",              "Down -",      true,  lower},
    {{Key::n, Key::n},                         "N",      "normal lines on/off",              "N lines",     false, plain<toggle_normals>},
    {{Key::f, Key::f},                         "F",      "egg normals fixed/raw",            "F fix",       false, plain<toggle_fixed>},
    {{Key::g, Key::g},                         "G",      "shading fragment/vertex/surface",  "G shading",   false, plain<toggle_shading>},
    {{Key::m, Key::m},                         "M",      "model phong/fixed-function",       "M model",     false, plain<toggle_model>},
    {{Key::o, Key::o},                         "O",      "object egg/sphere",                "O object",    false, plain<toggle_shape>},
    {{Key::x, Key::x},                         "X",      "object from its mesh/ray-cast",    "X ray-cast",  false, plain<toggle_ray_cast>},
    {{Key::left_bracket, Key::left_bracket},   "[",      "egg N halved",                     "[ N/2",       false, coarser},
    {{Key::right_bracket, Key::right_bracket}, "]",      "egg N doubled",                    "] N*2",       false, finer},
    {{Key::l, Key::l},                         "L",      "light markers on/off",             "L markers",   false, plain<toggle_markers>},
    {{Key::a, Key::a},                         "A",      "samples per pixel (Shift: back)" , "A samples",   false, next_samples},
    {{Key::t, Key::t},                         "T",      "term view (Shift: back)",          "T term",      false, next_term},
    {{Key::i, Key::i},                         "I",      "inspect the pixel under the cursor", "I inspect", false, ask_inspect},
    {{Key::p, Key::p},                         "P",      "save a screenshot",                "P shot",      false, ask_screenshot},
    {{Key::s, Key::s},                         "S",      "save the scene",                   "S save",      false, ask_save_scene},
    {{Key::r, Key::r},                         "R",      "reset scene and selection",        "R reset",     false, plain<reset>},
    {{Key::h, Key::h},                         "H",      "this help on/off",                 "H help",      false, plain<toggle_help>},
    {{Key::e, Key::e},                         "E",      "the panel of values on/off",       "E panel",     false, plain<toggle_panel>},
    {{Key::escape, Key::q},                    "Esc Q",  "quit",                             "Q quit",      false, ask_quit},
};
// clang-format on

// A key the viewer does not bind says so once (its repeats stay quiet), and where the keys are.
void unbound_key(Update& u, const KeyEvent& e) {
    if (e.repeat) return;
    say(u, (e.name.empty() ? std::string("that key") : "the key " + e.name) +
               " does nothing here: H shows the keys");
}

void on_key(Update& u, const KeyEvent& e) {
    if (e.key == Key::other) return unbound_key(u, e);
    for (const Binding& b : kBindings) {
        if (b.keys[0] != e.key && b.keys[1] != e.key) continue;
        if (e.repeat && !b.repeats) return;
        Scene before = u.state.scene;
        b.act(u, e.shift);
        // A held key says where the range stops once, as a press there does: a repeat that changes
        // nothing is quiet when its key said the same before (or no press of it came first).
        std::vector<std::string>& said = u.state.held_key_lines;
        if (e.repeat && u.state.scene == before && (said.empty() || u.lines == said)) u.lines.clear();
        if (!b.repeats)
            said.clear();
        else if (!u.lines.empty())
            said = u.lines;
        return;
    }
}

}  // namespace

double step_tenths(double value, int steps) {
    // The slack absorbs the rounding of value·10 (0.3·10 need not be exactly 3).
    constexpr double kSlack = 1e-6;
    double tenths =
        steps > 0 ? std::floor(value * 10.0 + kSlack) + 1.0 : std::ceil(value * 10.0 - kSlack) - 1.0;
    return std::clamp(tenths, 0.0, 10.0) / 10.0;
}

ViewerState initial_state(const Scene& scene, int window_width, std::string scene_name) {
    ViewerState s;
    s.scene = scene;
    s.start_scene = scene;
    s.scene_name = std::move(scene_name);
    s.camera = camera_orbit(scene.camera);
    s.window_width = window_width;
    return s;
}

Update handle_event(ViewerState state, const Event& event) {
    Update u{std::move(state), {}, {}};
    std::visit(
        [&u](const auto& e) {
            using E = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<E, KeyEvent>) on_key(u, e);
            if constexpr (std::is_same_v<E, ButtonEvent>) on_button(u, e);
            if constexpr (std::is_same_v<E, CursorEvent>) on_cursor(u, e);
            if constexpr (std::is_same_v<E, ScrollEvent>) on_scroll(u, e);
            if constexpr (std::is_same_v<E, PanelEvent>) on_panel(u, e);
            if constexpr (std::is_same_v<E, ResizeEvent>) {
                u.state.window_width = e.width;
                u.state.window_height = e.height;
            }
        },
        event);
    return u;
}

std::string component_name(int component) {
    static const char* const kColours[] = {"ambient", "diffuse", "specular"};
    static const char kChannels[] = {'R', 'G', 'B'};
    return std::string(kColours[component / 3]) + "." + kChannels[component % 3];
}

std::string colour_line(const ViewerState& s) {
    const SceneLight& light = s.scene.lights.at(s.light);
    auto group = [](const char* name, glm::dvec3 c) {
        return std::string(name) + " " + fixed2(c.r) + " " + fixed2(c.g) + " " + fixed2(c.b) + "  ";
    };
    return "light " + std::to_string(s.light) + "  " + group("ambient", light.ambient) +
           group("diffuse", light.diffuse) + group("specular", light.specular) + "[" +
           component_name(s.component) + "]";
}

std::string selection_name(const ViewerState& s) {
    return s.tuning_coefficient ? coefficient_name(s.coefficient) : component_name(s.component);
}

std::string window_title(const ViewerState& s, double frame_ms) {
    std::string selection = s.scene.lights.empty()
                                ? "no lights"
                                : "light " + std::to_string(s.light) + " " + selection_name(s);
    return "phonglab — " + selection + " — " + fixed1(frame_ms) + " ms";
}

std::vector<std::string> key_lines(bool brief) {
    std::vector<std::string> lines;
    for (const Binding& b : kBindings)
        lines.push_back(brief ? b.brief : std::string(b.label) + "  " + b.what);
    return lines;
}

}  // namespace phonglab::app
