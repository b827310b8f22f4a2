#include "phonglab/app/controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "phonglab/core/auto_tessellation.h"
#include "phonglab/core/camera.h"
#include "phonglab/core/camera_clearance.h"

namespace phonglab::app {
namespace {

using Action = void (*)(Update&);

void say(Update& u, std::string line) {
    u.lines.push_back(std::move(line));
}

std::string fixed2(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}

std::string fixed1(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
}

SceneLight* selected_light(ViewerState& s) {
    return s.light < static_cast<int>(s.scene.lights.size()) ? &s.scene.lights[s.light] : nullptr;
}

double& component_value(SceneLight& light, int component) {
    glm::dvec3* colours[] = {&light.ambient, &light.diffuse, &light.specular};
    return (*colours[component / 3])[component % 3];
}

void step_colour(Update& u, int steps) {
    SceneLight* light = selected_light(u.state);
    if (!light) return say(u, "no lights in the scene: nothing to change");
    double& value = component_value(*light, u.state.component);
    value = step_tenths(value, steps);
    say(u, colour_line(u.state));
}

void next_light(Update& u) {
    int count = static_cast<int>(u.state.scene.lights.size());
    if (count == 0) return say(u, "no lights to select: the scene has none");
    u.state.light = (u.state.light + 1) % count;
    say(u, "selected light " + std::to_string(u.state.light) + (count == 1 ? " (the only light)" : ""));
}

void next_component(Update& u) {
    u.state.component = (u.state.component + 1) % kComponentCount;
    if (selected_light(u.state)) return say(u, colour_line(u.state));
    say(u, "selected " + component_name(u.state.component) + " (the scene has no lights)");
}

void toggle_normals(Update& u) {
    bool& shown = u.state.scene.overlays.normals;
    shown = !shown;
    say(u, shown ? "normals: shown" : "normals: hidden");
}

void toggle_fixed(Update& u) {
    NormalMode& mode = u.state.scene.object.normals;
    mode = mode == NormalMode::fixed ? NormalMode::raw : NormalMode::fixed;
    say(u, mode == NormalMode::fixed ? "normals: fixed" : "normals: raw");
}

void toggle_shading(Update& u) {
    ShadingRate& rate = u.state.scene.lighting.shading;
    rate = rate == ShadingRate::fragment ? ShadingRate::vertex : ShadingRate::fragment;
    say(u, rate == ShadingRate::fragment ? "shading: fragment" : "shading: vertex");
}

void toggle_model(Update& u) {
    LightingModel& model = u.state.scene.lighting.model.model;
    double shininess = u.state.scene.material.shininess;
    if (model == LightingModel::phong && shininess > kMaxFixedFunctionShininess)
        return say(u, "model: stays phong: shininess " + fixed1(shininess) +
                          " is above fixed-function's limit of " + fixed1(kMaxFixedFunctionShininess));
    model = model == LightingModel::phong ? LightingModel::fixed_function : LightingModel::phong;
    say(u, model == LightingModel::phong ? "model: phong" : "model: fixed-function");
}

void toggle_shape(Update& u) {
    Shape& shape = u.state.scene.object.shape;
    shape = shape == Shape::egg ? Shape::sphere : Shape::egg;
    say(u, shape == Shape::egg ? "object: egg" : "object: sphere");
}

// The egg's grid scaled by `factor` (½ or 2) within the mesh limits. The sphere keeps the
// slices and stacks of its scene: they are gluSphere's parameters, which the lab's sample fixes.
void scale_tessellation(Update& u, double factor) {
    ObjectSettings& object = u.state.scene.object;
    if (object.shape == Shape::sphere)
        return say(u, "tessellation: the sphere keeps its " + std::to_string(object.slices) + " slices and " +
                          std::to_string(object.stacks) + " stacks; [ and ] change the egg");
    // "auto" becomes the N it resolves to for this window, then a fixed N (R goes back to the scene's).
    bool was_auto = object.tessellation == kAutoTessellation;
    int n = was_auto ? resolved_object(u.state.scene, u.state.window_width, u.state.window_height).tessellation
                     : object.tessellation;
    object.tessellation = std::clamp(static_cast<int>(n * factor), kMinTessellation, kMaxTessellation);
    say(u, "tessellation: " + std::to_string(object.tessellation) +
               (was_auto ? " (was auto: " + std::to_string(n) + ")" : ""));
}

void toggle_markers(Update& u) {
    bool& shown = u.state.scene.overlays.light_markers;
    shown = !shown;
    say(u, shown ? "markers: shown" : "markers: hidden");
}

void toggle_help(Update& u) {
    u.state.help = !u.state.help;
    say(u, u.state.help ? "help: shown" : "help: hidden");
}

void reset(Update& u) {
    ViewerState& s = u.state;
    s.scene = s.start_scene;
    s.camera = camera_orbit(s.scene.camera);
    s.drag = Drag::none;
    say(u, "reset");
}

struct Binding {
    std::array<Key, 2> keys;  // the second repeats the first where one key suffices
    const char* label;
    const char* what;
    bool repeats;  // acts on the window system's auto-repeat too
    Action act;
};

// clang-format off
void raise(Update& u) { step_colour(u, +1); }
void lower(Update& u) { step_colour(u, -1); }
void coarser(Update& u) { scale_tessellation(u, 0.5); }
void finer(Update& u) { scale_tessellation(u, 2.0); }
void ask_screenshot(Update& u) { u.effects.push_back(Effect::save_screenshot); }
void ask_save_scene(Update& u) { u.effects.push_back(Effect::save_scene); }
void ask_quit(Update& u) { u.effects.push_back(Effect::quit); }

const Binding kBindings[] = {
    {{Key::tab, Key::tab},                     "Tab",    "next light",                 false, next_light},
    {{Key::c, Key::c},                         "C",      "next colour component",      false, next_component},
    {{Key::up, Key::equal},                    "Up =",   "component + 0.1",            true,  raise},
    {{Key::down, Key::minus},                  "Down -", "component - 0.1",            true,  lower},
    {{Key::n, Key::n},                         "N",      "normal lines on/off",        false, toggle_normals},
    {{Key::f, Key::f},                         "F",      "normals fixed/raw",          false, toggle_fixed},
    {{Key::g, Key::g},                         "G",      "shading fragment/vertex",    false, toggle_shading},
    {{Key::m, Key::m},                         "M",      "model phong/fixed-function", false, toggle_model},
    {{Key::o, Key::o},                         "O",      "object egg/sphere",          false, toggle_shape},
    {{Key::left_bracket, Key::left_bracket},   "[",      "tessellation halved",        false, coarser},
    {{Key::right_bracket, Key::right_bracket}, "]",      "tessellation doubled",       false, finer},
    {{Key::l, Key::l},                         "L",      "light markers on/off",       false, toggle_markers},
    {{Key::p, Key::p},                         "P",      "save a screenshot",          false, ask_screenshot},
    {{Key::s, Key::s},                         "S",      "save the scene",             false, ask_save_scene},
    {{Key::r, Key::r},                         "R",      "reset the scene",            false, reset},
    {{Key::h, Key::h},                         "H",      "this help on/off",           false, toggle_help},
    {{Key::escape, Key::q},                    "Esc Q",  "quit",                       false, ask_quit},
};
// clang-format on

void on_key(Update& u, const KeyEvent& e) {
    for (const Binding& b : kBindings) {
        if (b.keys[0] != e.key && b.keys[1] != e.key) continue;
        if (e.repeat && !b.repeats) return;
        std::vector<SceneLight> before = u.state.scene.lights;
        b.act(u);
        // A key held at the end of the range: its first press said so, the repeats stay quiet.
        if (e.repeat && u.state.scene.lights == before) u.lines.clear();
        return;
    }
}

void on_button(Update& u, const ButtonEvent& e) {
    ViewerState& s = u.state;
    Drag drag = e.button == MouseButton::left ? Drag::light : Drag::camera;
    if (e.pressed) {
        if (s.drag != Drag::none) return;  // one drag at a time: the first button keeps it
        s.drag = drag;
        s.cursor = e.cursor;
        return;
    }
    if (s.drag != drag) return;
    s.drag = Drag::none;
    if (drag == Drag::camera)
        return say(u, "camera at theta " + fixed1(s.camera.theta_deg) + " phi " + fixed1(s.camera.phi_deg) +
                          " distance " + fixed2(s.camera.radius));
    if (const SceneLight* light = selected_light(s))
        say(u, "light " + std::to_string(s.light) + " at theta " + fixed1(light->orbit.theta_deg) + " phi " +
                   fixed1(light->orbit.phi_deg));
}

// A dragged orbit with its angles rounded to 1e-9°: sums of dx·pix2angle (360/800 = 0.45 has no
// exact double) drift by an ulp a step, and a saved scene would read theta_deg −6.999999999999998
// where the console said −7.0. A billionth of a degree moves a light 2e-10 of its radius.
Orbit dragged(const Orbit& orbit, glm::dvec2 delta, double pix2angle) {
    auto tidy = [](double degrees) { return wrap_degrees(std::round(degrees * 1e9) / 1e9); };  // 180 → −180
    Orbit moved = orbit_dragged(orbit, delta.x, delta.y, pix2angle);
    moved.theta_deg = tidy(moved.theta_deg);
    moved.phi_deg = tidy(moved.phi_deg);
    return moved;
}

void on_cursor(Update& u, const CursorEvent& e) {
    ViewerState& s = u.state;
    glm::dvec2 delta = e.cursor - s.cursor;
    s.cursor = e.cursor;
    double pix2angle = pix2angle_deg(s.window_width);
    if (s.drag == Drag::light) {
        if (SceneLight* light = selected_light(s)) light->orbit = dragged(light->orbit, delta, pix2angle);
    } else if (s.drag == Drag::camera) {
        s.camera = dragged(s.camera, delta, pix2angle);
        s.scene.camera = orbit_camera(s.scene.camera, s.camera);
    }
}

void on_scroll(Update& u, const ScrollEvent& e) {
    ViewerState& s = u.state;
    // Never into the object or so close that the near plane cuts it: the closest point from this side.
    double aspect = s.window_height > 0 ? static_cast<double>(s.window_width) / s.window_height : 1.0;
    double closest =
        std::max(kMinCameraDistance, closest_camera_distance(s.scene, s.scene.camera.target,
                                                             glm::normalize(orbit_offset(s.camera)), aspect));
    double wanted = s.camera.radius * std::pow(kScrollFactor, e.dy);
    s.camera.radius =
        std::clamp(wanted, std::min(closest, s.camera.radius), std::max(closest, kMaxCameraDistance));
    s.scene.camera = orbit_camera(s.scene.camera, s.camera);
    say(u, "camera distance " + fixed2(s.camera.radius));
}

}  // namespace

double step_tenths(double value, int steps) {
    // The slack absorbs the rounding of value·10 (0.3·10 need not be exactly 3).
    constexpr double kSlack = 1e-6;
    double tenths =
        steps > 0 ? std::floor(value * 10.0 + kSlack) + 1.0 : std::ceil(value * 10.0 - kSlack) - 1.0;
    return std::clamp(tenths, 0.0, 10.0) / 10.0;
}

ViewerState initial_state(const Scene& scene, int window_width) {
    ViewerState s;
    s.scene = scene;
    s.start_scene = scene;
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

std::string window_title(const ViewerState& s, double frame_ms) {
    std::string selection = s.scene.lights.empty()
                                ? "no lights"
                                : "light " + std::to_string(s.light) + " " + component_name(s.component);
    return "phonglab — " + selection + " — " + fixed1(frame_ms) + " ms";
}

// The selected light's colours, one per line, the selected value in brackets.
std::string light_table(const ViewerState& s) {
    if (s.scene.lights.empty()) return "no lights\n";
    SceneLight light = s.scene.lights[s.light];
    std::string text =
        "light " + std::to_string(s.light) + " of " + std::to_string(s.scene.lights.size()) + "\n";
    const char* names[] = {"ambient ", "diffuse ", "specular"};
    for (int colour = 0; colour < 3; ++colour) {
        text += names[colour];
        for (int channel = 0; channel < 3; ++channel) {
            bool selected = s.component == colour * 3 + channel;
            std::string value = fixed2(component_value(light, colour * 3 + channel));
            text += selected ? " [" + value + "]" : "  " + value + " ";
        }
        text += "\n";
    }
    return text;
}

std::string help_text(const ViewerState& s) {
    const Scene& scene = s.scene;
    std::string text = light_table(s);
    text += std::string("object ") + (scene.object.shape == Shape::egg ? "egg" : "sphere") +
            "  tessellation " +
            (scene.object.tessellation == kAutoTessellation ? std::string("auto")
                                                             : std::to_string(scene.object.tessellation)) +
            "  normals " +
            (scene.object.normals == NormalMode::fixed ? "fixed" : "raw") + "\nshading " +
            (scene.lighting.shading == ShadingRate::fragment ? "fragment" : "vertex") + "  model " +
            (scene.lighting.model.model == LightingModel::phong ? "phong" : "fixed-function") + "\n\n";
    for (const Binding& b : kBindings) text += std::string(b.label) + "  " + b.what + "\n";
    return text + "left drag  move the light\nright drag  orbit the camera\nscroll  camera distance\n";
}

}  // namespace phonglab::app
