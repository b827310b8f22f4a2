#include "phonglab/app/viewer/panel_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "app/viewer/coefficient_keys.h"
#include "app/viewer/controller_support.h"
#include "app/viewer/panel_events.h"
#include "app/viewer/pointer_events.h"
#include "app/viewer/scene_settings.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

constexpr LightingTerm kTerms[] = {LightingTerm::colour,   LightingTerm::ambient,     LightingTerm::diffuse,
                                   LightingTerm::specular, LightingTerm::attenuation, LightingTerm::n_dot_l};
const char* const kColourNames[] = {"ambient", "diffuse", "specular"};
constexpr int kMaxSphereDivisions = 239;  // the scene file's most slices and stacks, as gluSphere draws

PanelValue value_of(std::string id, std::string label, std::string group, PanelControl control, glm::dvec3 value) {
    PanelValue v;
    v.id = std::move(id);
    v.label = std::move(label);
    v.group = std::move(group);
    v.control = control;
    v.value = value;
    return v;
}
PanelValue colour(std::string id, std::string label, std::string group, glm::dvec3 value) {
    return value_of(std::move(id), std::move(label), std::move(group), PanelControl::colour, value);
}
PanelValue slider(std::string id, std::string label, std::string group, double value, double low, double high,
                  bool logarithmic = false, PanelControl control = PanelControl::slider, double second = 0) {
    PanelValue v = value_of(std::move(id), std::move(label), std::move(group), control, {value, second, 0});
    v.low = low;
    v.high = std::max(high, value);  // a value beyond the slider's usual end widens it
    v.logarithmic = logarithmic;
    return v;
}
PanelValue choice(std::string id, std::string label, std::string group, int index, std::vector<std::string> words) {
    PanelValue v = value_of(std::move(id), std::move(label), std::move(group), PanelControl::choice, {index, 0, 0});
    v.choices = std::move(words);
    return v;
}
PanelValue toggle(std::string id, std::string label, std::string group, bool on) {
    return value_of(std::move(id), std::move(label), std::move(group), PanelControl::toggle, {on ? 1 : 0, 0, 0});
}

std::string light_prefix(int light) {
    return "/lights/" + std::to_string(light) + "/";
}

// The values, none marked filled in yet.
std::vector<PanelValue> listed(const ViewerState& s, int drawn_n) {
    std::vector<PanelValue> v;
    const Scene& scene = s.scene;
    if (!scene.lights.empty() && s.light < static_cast<int>(scene.lights.size())) {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < scene.lights.size(); ++i) names.push_back("light " + std::to_string(i));
        v.push_back(choice("viewer/light", "selected light (Tab)", "lights", s.light, names));
        const SceneLight& light = scene.lights[static_cast<std::size_t>(s.light)];
        std::string at = light_prefix(s.light), group = "light " + std::to_string(s.light);
        v.push_back(colour(at + "ambient", "ambient (I_a)", group, light.ambient));
        v.push_back(colour(at + "diffuse", "diffuse (I_d)", group, light.diffuse));
        v.push_back(colour(at + "specular", "specular (I_s)", group, light.specular));
        v.push_back(slider(at + "orbit/theta_deg", "theta_deg", group, light.orbit.theta_deg, -180, 180));
        v.push_back(slider(at + "orbit/phi_deg", "phi_deg", group, light.orbit.phi_deg, -180, 180));
        v.push_back(slider(at + "orbit/radius", "radius (r)", group, light.orbit.radius,
                           lowest_light_radius(scene.object, light.orbit), 100, true));
        v.push_back(slider(at + "attenuation/constant", "constant (a)", group, light.attenuation.constant, 0, 10, true));
        v.push_back(slider(at + "attenuation/linear", "linear (b)", group, light.attenuation.linear, 0, 1, true));
        v.push_back(slider(at + "attenuation/quadratic", "quadratic (c)", group, light.attenuation.quadratic, 0, 0.1, true));
    }
    const Material& m = scene.material;
    v.push_back(colour("/material/ambient", "ambient (k_a)", "material", m.ambient));
    v.push_back(colour("/material/diffuse", "diffuse (k_d)", "material", m.diffuse));
    v.push_back(colour("/material/specular", "specular (k_s)", "material", m.specular));
    bool fixed_function = scene.lighting.model.model == LightingModel::fixed_function;
    v.push_back(slider("/material/shininess", "shininess (n)", "material", m.shininess, 0,
                       fixed_function ? kMaxFixedFunctionShininess : 10000, true));
    const ObjectSettings& o = scene.object;
    v.push_back(choice("/object/shape", "shape (O)", "object", o.shape == Shape::egg ? 0 : 1, {"egg", "sphere"}));
    if (o.shape == Shape::egg) {  // the shape drawn's settings; the other's are kept as they are
        v.push_back(slider("/object/tessellation", "tessellation (N)", "object", o.tessellation, kMinKeyTessellation,
                           512, true, PanelControl::tessellation,
                           drawn_n > 0 ? drawn_n : resolved_object(scene, s.window_width, s.window_height).tessellation));
        v.push_back(choice("/object/normals", "normals (F)", "object", o.normals == NormalMode::fixed ? 0 : 1,
                           {"fixed", "raw"}));
    } else {
        v.push_back(slider("/object/radius", "radius", "object", o.radius, 0.1, 10, true));
        v.push_back(slider("/object/slices", "slices", "object", o.slices, 3, kMaxSphereDivisions));
        v.back().whole = true;
        v.push_back(slider("/object/stacks", "stacks", "object", o.stacks, 2, kMaxSphereDivisions));
        v.back().whole = true;
    }
    const LightingSettings& l = scene.lighting;
    v.push_back(choice("/lighting/model", "model (M)", "lighting", fixed_function ? 1 : 0, {"phong", "fixed-function"}));
    v.push_back(choice("/lighting/shading", "shading (G)", "lighting", static_cast<int>(l.shading),
                       {"fragment", "vertex", "surface"}));
    v.push_back(choice("/lighting/attenuation_distance", "attenuation_distance (d)", "lighting",
                       l.model.attenuation_distance == AttenuationDistance::light ? 0 : 1, {"light", "viewer"}));
    v.push_back(colour("/lighting/global_ambient", "global_ambient", "lighting", l.model.global_ambient));
    std::vector<std::string> counts;
    int sample_index = 0;
    for (std::size_t i = 0; i < s.offered_samples.size(); ++i) {
        counts.push_back(std::to_string(s.offered_samples[i]));
        if (s.offered_samples[i] == scene.samples) sample_index = static_cast<int>(i);
    }
    v.push_back(choice("/samples", "samples (A)", "image", sample_index, counts));
    std::vector<std::string> terms;
    for (LightingTerm term : kTerms) terms.push_back(term_name(term));
    v.push_back(choice("viewer/term", "term view (T)", "image", static_cast<int>(l.model.term), terms));
    v.push_back(toggle("viewer/ray_cast", "ray-cast, no mesh (X)", "image", s.ray_cast));
    v.push_back(colour("/background", "background", "image", scene.background));
    v.push_back(toggle("/overlays/normals", "normals (N)", "overlays", scene.overlays.normals));
    v.push_back(slider("/overlays/normal_length", "normal_length", "overlays", scene.overlays.normal_length, 0.01, 10, true));
    v.push_back(toggle("/overlays/light_markers", "light_markers (L)", "overlays", scene.overlays.light_markers));
    v.push_back(slider("viewer/camera/theta_deg", "theta_deg", "camera", s.camera.theta_deg, -180, 180));
    v.push_back(slider("viewer/camera/phi_deg", "phi_deg", "camera", s.camera.phi_deg, -180, 180));
    v.push_back(slider("viewer/camera/distance", "distance", "camera", s.camera.radius, kMinCameraDistance,
                       kMaxCameraDistance, true));
    v.push_back(slider("/camera/fovy_deg", "fovy_deg", "camera", scene.camera.fovy_deg, 10, 150));
    return v;
}

// Whether the scene file wrote the value at `pointer` (itself or anything below it).
bool written(const std::vector<std::string>& pointers, const std::string& pointer) {
    // std::any_of, not std::ranges: the web build's libc++ (emscripten 3.1.6) has no ranges algorithms.
    return std::any_of(pointers.begin(), pointers.end(), [&](const std::string& p) {
        return p == pointer || (p.size() > pointer.size() && p.starts_with(pointer) && p[pointer.size()] == '/');
    });
}

// The light `id` names ("/lights/2/diffuse" → 2) and what follows its index, or −1.
int light_of(std::string_view id, std::string_view& rest) {
    constexpr std::string_view kLights = "/lights/";
    if (!id.starts_with(kLights)) return -1;
    id.remove_prefix(kLights.size());
    std::size_t slash = id.find('/');
    if (slash == std::string_view::npos || slash == 0) return -1;
    int light = 0;
    for (char c : id.substr(0, slash)) {
        if (c < '0' || c > '9') return -1;
        light = light * 10 + (c - '0');
    }
    rest = id.substr(slash + 1);
    return light;
}

std::string colour_text(const char* name, glm::dvec3 c) {
    return std::string(name) + " " + fixed2(c.r) + " " + fixed2(c.g) + " " + fixed2(c.b);
}

// The first channel that differs, else 0.
int changed_channel(glm::dvec3 before, glm::dvec3 now) {
    for (int c = 0; c < 3; ++c)
        if (before[c] != now[c]) return c;
    return 0;
}

glm::dvec3 clamped_colour(glm::dvec3 c) {
    return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0));
}

// A coefficient set as the K and ± keys would, and said in their line.
void set_coefficient(Update& u, int coefficient, double wanted) {
    ViewerState& s = u.state;
    Step step = settled_coefficient(s.scene, s.light, coefficient, wanted);
    coefficient_value(s.scene, s.light, coefficient) = step.value;
    s.tuning_coefficient = true;
    s.coefficient = coefficient;
    std::string line = coefficient <= kShininessCoefficient ? material_line(s.scene, coefficient)
                                                            : attenuation_line(s.scene, s.light, coefficient);
    say(u, line + (step.clamp.empty() ? "" : " (" + step.clamp + ")"));
}

void set_light_value(Update& u, int light, std::string_view what, const PanelEvent& value) {
    ViewerState& s = u.state;
    if (light != s.light) select_light(u, light);
    SceneLight& l = s.scene.lights[static_cast<std::size_t>(light)];
    for (int c = 0; c < 3; ++c) {
        if (what != kColourNames[c]) continue;
        glm::dvec3* colours[] = {&l.ambient, &l.diffuse, &l.specular};
        glm::dvec3 now = clamped_colour(value.value);
        s.component = c * 3 + changed_channel(*colours[c], now);
        s.tuning_coefficient = false;
        *colours[c] = now;
        return say(u, colour_line(s));
    }
    if (what == "orbit/theta_deg" || what == "orbit/phi_deg") {
        (what == "orbit/theta_deg" ? l.orbit.theta_deg : l.orbit.phi_deg) = value.value.x;
        return say(u, "light " + std::to_string(light) + " at theta " + fixed1(l.orbit.theta_deg) + " phi " +
                          fixed1(l.orbit.phi_deg));
    }
    if (what == "orbit/radius") return set_coefficient(u, kRadiusCoefficient, value.value.x);
    const std::string_view kTermsOfA[] = {"attenuation/constant", "attenuation/linear", "attenuation/quadratic"};
    for (int i = 0; i < 3; ++i)
        if (what == kTermsOfA[i]) return set_coefficient(u, kShininessCoefficient + 1 + i, value.value.x);
    say(u, "the panel's " + value.id + " is not a value of the scene");
}

void set_tessellation(Update& u, double wanted) {
    ViewerState& s = u.state;
    int n = wanted < 0.5 ? kAutoTessellation
                         : std::clamp(static_cast<int>(std::lround(wanted)), kMinKeyTessellation, kMaxTessellation);
    s.scene.object.tessellation = n;
    s.steps = {};
    if (n != kAutoTessellation) return say(u, "tessellation: N = " + std::to_string(n));
    int drawn = resolved_object(s.scene, s.window_width, s.window_height).tessellation;
    say(u, "tessellation: auto, N = " + std::to_string(drawn) + " at " + std::to_string(s.window_width) + "x" +
               std::to_string(s.window_height));
}

// The sphere's gluSphere parameters, within the scene file's ranges; the [ and ] keys' line for the
// sphere says the same.
void set_sphere(Update& u, const std::string& id, double wanted) {
    ObjectSettings& o = u.state.scene.object;
    if (id == "/object/radius") {
        o.radius = std::clamp(wanted, 0.01, 1000.0);
        return say(u, "sphere: radius " + fixed2(o.radius));
    }
    int whole = static_cast<int>(std::lround(wanted));
    (id == "/object/slices" ? o.slices : o.stacks) = std::clamp(whole, id == "/object/slices" ? 3 : 2, kMaxSphereDivisions);
    say(u, "tessellation: the sphere has " + std::to_string(o.slices) + " slices and " + std::to_string(o.stacks) +
               " stacks");
}

void set_camera(Update& u, const std::string& id, double wanted) {
    ViewerState& s = u.state;
    if (id == "viewer/camera/theta_deg") s.camera.theta_deg = wrap_degrees(wanted);
    if (id == "viewer/camera/phi_deg") s.camera.phi_deg = wrap_degrees(wanted);
    if (id == "viewer/camera/distance") s.camera.radius = allowed_camera_distance(s, wanted);
    s.scene.camera = orbit_camera(s.scene.camera, s.camera);
    say(u, camera_line(s));
}

}  // namespace

std::vector<PanelValue> panel_values(const ViewerState& s, int drawn_tessellation) {
    std::vector<PanelValue> values = listed(s, drawn_tessellation);
    if (!s.file_pointers) return values;
    // Filled in: the file left it out, and it is still the value the viewer filled in.
    ViewerState started = s;
    started.scene = s.start_scene;
    std::vector<PanelValue> at_start = listed(started, drawn_tessellation);
    for (PanelValue& value : values) {
        if (!value.id.starts_with("/") || written(*s.file_pointers, value.id)) continue;
        auto start = std::find_if(at_start.begin(), at_start.end(), [&](const PanelValue& v) { return v.id == value.id; });
        value.filled_in = start != at_start.end() && start->value == value.value;
    }
    return values;
}

void on_panel(Update& u, const PanelEvent& event) {
    ViewerState& s = u.state;
    // A slider hands over a float (ImGui's) or a slider position's double (the page's): six
    // significant digits, all a float holds, so that a saved scene reads 60.123, not 60.1230010986328.
    PanelEvent v = event;
    for (int c = 0; c < 3; ++c) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v.value[c]);
        v.value[c] = std::strtod(text, nullptr);
    }
    const std::string& id = v.id;
    int index = static_cast<int>(std::lround(v.value.x));
    int lights = static_cast<int>(s.scene.lights.size());
    std::string_view rest;
    if (int light = light_of(id, rest); light >= 0) {
        if (light >= lights) return say(u, "the panel's light " + std::to_string(light) + " is not in the scene");
        return set_light_value(u, light, rest, v);
    }
    if (id == "viewer/light") {
        if (index < 0 || index >= lights) return say(u, "no light " + std::to_string(index) + " to select");
        return select_light(u, index);
    }
    for (int c = 0; c < 3; ++c)
        if (id == std::string("/material/") + kColourNames[c]) {
            glm::dvec3* colours[] = {&s.scene.material.ambient, &s.scene.material.diffuse, &s.scene.material.specular};
            glm::dvec3 now = clamped_colour(v.value);
            int coefficient = c * 3 + changed_channel(*colours[c], now);
            *colours[c] = now;
            return set_coefficient(u, coefficient, now[coefficient % 3]);
        }
    if (id == "/material/shininess") return set_coefficient(u, kShininessCoefficient, v.value.x);
    if (id == "/object/shape") return set_shape(u, index == 0 ? Shape::egg : Shape::sphere);
    if (id == "/object/tessellation") return set_tessellation(u, v.value.x);
    if (id == "/object/radius" || id == "/object/slices" || id == "/object/stacks") return set_sphere(u, id, v.value.x);
    if (id == "/camera/fovy_deg") {
        s.scene.camera.fovy_deg = std::clamp(v.value.x, 1.0, 179.0);
        return say(u, "camera fovy_deg " + fixed1(s.scene.camera.fovy_deg));
    }
    if (id == "/object/normals") return set_normal_mode(u, index == 0 ? NormalMode::fixed : NormalMode::raw);
    if (id == "/lighting/model") return set_model(u, index == 0 ? LightingModel::phong : LightingModel::fixed_function);
    if (id == "/lighting/shading") return set_shading(u, static_cast<ShadingRate>(std::clamp(index, 0, 2)));
    if (id == "/lighting/attenuation_distance") {
        s.scene.lighting.model.attenuation_distance = index == 0 ? AttenuationDistance::light : AttenuationDistance::viewer;
        return say(u, std::string("attenuation_distance: ") + (index == 0 ? "light" : "viewer"));
    }
    if (id == "/lighting/global_ambient") {
        s.scene.lighting.model.global_ambient = clamped_colour(v.value);
        return say(u, colour_text("global_ambient", s.scene.lighting.model.global_ambient));
    }
    if (id == "/samples") {
        if (index < 0 || index >= static_cast<int>(s.offered_samples.size()))
            return say(u, "samples: this GL context offers none at that index");
        return set_samples(u, s.offered_samples[static_cast<std::size_t>(index)]);
    }
    if (id == "viewer/term") return set_term(u, kTerms[std::clamp(index, 0, 5)]);
    if (id == "viewer/ray_cast") return set_ray_cast(u, index != 0);
    if (id == "/background") {
        s.scene.background = clamped_colour(v.value);
        return say(u, colour_text("background", s.scene.background));
    }
    if (id == "/overlays/normals") return set_normal_lines(u, index != 0);
    if (id == "/overlays/normal_length") {
        s.scene.overlays.normal_length = std::clamp(v.value.x, 0.01, 100.0);
        return say(u, "normal_length " + fixed2(s.scene.overlays.normal_length));
    }
    if (id == "/overlays/light_markers") return set_markers(u, index != 0);
    if (id.starts_with("viewer/camera/")) return set_camera(u, id, v.value.x);
    say(u, "the panel's " + id + " is not a value of the scene");
}

}  // namespace phonglab::app
