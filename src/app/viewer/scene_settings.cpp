#include "app/viewer/scene_settings.h"

#include "app/viewer/coefficient_keys.h"
#include "app/viewer/controller_support.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {

void set_normal_lines(Update& u, bool shown) {
    u.state.scene.overlays.normals = shown;
    say(u, shown ? "normals: shown" : "normals: hidden");
}

void set_normal_mode(Update& u, NormalMode mode) {
    if (u.state.scene.object.shape == Shape::sphere)
        return say(
            u, "normals: the sphere's are exact (position / radius), nothing to fix; F changes the egg's");
    u.state.scene.object.normals = mode;
    say(u, mode == NormalMode::fixed ? "normals: fixed" : "normals: raw");
}

void set_shading(Update& u, ShadingRate rate) {
    u.state.scene.lighting.shading = rate;
    say(u, std::string("shading: ") + shading_rate_name(rate));
}

void set_model(Update& u, LightingModel model) {
    double shininess = u.state.scene.material.shininess;
    if (model == LightingModel::fixed_function && shininess > kMaxFixedFunctionShininess)
        return say(u, "model: stays phong: shininess " + fixed1(shininess) +
                          " is above fixed-function's limit of " + fixed1(kMaxFixedFunctionShininess));
    u.state.scene.lighting.model.model = model;
    say(u, model == LightingModel::phong ? "model: phong" : "model: fixed-function");
}

void set_shape(Update& u, Shape shape) {
    u.state.scene.object.shape = shape;
    say(u, shape == Shape::egg ? "object: egg" : "object: sphere");
}

void set_ray_cast(Update& u, bool cast) {
    u.state.ray_cast = cast;
    if (!cast) return say(u, "object: drawn from its mesh");
    say(u, u.state.scene.samples > 1 ? "object: ray-cast, no mesh (one ray per pixel: the samples smooth the mesh only)"
                                     : "object: ray-cast, no mesh");
}

void set_markers(Update& u, bool shown) {
    u.state.scene.overlays.light_markers = shown;
    say(u, shown ? "markers: shown" : "markers: hidden");
}

void set_samples(Update& u, int samples) {
    u.state.scene.samples = samples;
    say(u, samples == 1 ? "samples: 1 per pixel (no antialiasing)"
                        : "samples: " + std::to_string(samples) + " per pixel (multisampled)");
}

void set_term(Update& u, LightingTerm term) {
    u.state.scene = with_term_view(std::move(u.state.scene), term);
    say(u, "term view: " + term_description(u.state.scene));
}

void set_help(Update& u, bool shown) {
    u.state.help = shown;
    say(u, shown ? "help: shown" : "help: hidden");
}

void set_panel(Update& u, bool shown) {
    u.state.panel = shown;
    say(u, shown ? "panel: shown" : "panel: hidden");
}

void select_light(Update& u, int light) {
    ViewerState& s = u.state;
    int count = static_cast<int>(s.scene.lights.size());
    s.light = light;
    say(u, "selected light " + std::to_string(light) + (count == 1 ? " (the only light)" : ""));
    const Orbit& orbit = s.scene.lights.at(light).orbit;
    say(u, "light " + std::to_string(light) + " at theta " + fixed1(orbit.theta_deg) + " phi " +
               fixed1(orbit.phi_deg) + " radius " + fixed2(orbit.radius));
    say(u, colour_line(s));
    say(u, attenuation_line(s.scene, light, s.tuning_coefficient ? s.coefficient : -1));
}

}  // namespace phonglab::app
