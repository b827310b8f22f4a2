// The scene's rules (docs/scene-file.md), checked on the Scene itself so that a scene from a file
// and one built in code meet the same ones.
#include "scene_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "phonglab/core/model/camera.h"
#include "phonglab/core/scene/camera_clearance.h"

namespace phonglab::scene_check {

Pointer Pointer::operator/(std::string_view key) const {
    Pointer child = *this;
    child.path_ += '/';
    for (char c : key) {  // RFC 6901: '~' and '/' are escaped as "~0" and "~1"
        if (c == '~')
            child.path_ += "~0";
        else if (c == '/')
            child.path_ += "~1";
        else
            child.path_ += c;
    }
    return child;
}

Pointer Pointer::operator/(std::size_t index) const {
    Pointer child = *this;
    child.path_ += '/' + std::to_string(index);
    return child;
}

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    auto escape = [&out](unsigned code) {
        constexpr char kHex[] = "0123456789abcdef";
        out += "\\u00";
        out += kHex[code >> 4];
        out += kHex[code & 0xf];
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        auto byte = static_cast<unsigned char>(text[i]);
        auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0u;
        if (byte < 0x20 || byte == 0x7f) {
            escape(byte);
        } else if (byte == 0xc2 && next >= 0x80 && next <= 0x9f) {  // U+0080..U+009F in UTF-8
            escape(next);
            ++i;
        } else {
            out += text[i];
        }
    }
    return out;
}

void fail(const Pointer& at, std::string message) {
    throw Problem{at.shown(), std::move(message)};
}

std::string number_text(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    // Whole numbers as a user types them ("2", not nlohmann's "2.0"); the rest round-trip exactly.
    if (x == std::trunc(x) && std::fabs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    return nlohmann::json(x).dump();
}

std::string Range::shown() const {
    // Appended piece by piece: "(" + std::string&& trips GCC 12's false -Wrestrict (GCC bug 105329).
    std::string text(lo_open ? "(" : "[");
    text += number_text(lo);
    text += ", ";
    text += number_text(hi);
    text += hi_open ? ")" : "]";
    if (why) text.append(" (").append(why).append(")");
    return text;
}

void check_range(const Pointer& at, double value, const Range& range, std::optional<std::string> text) {
    if (!text) text = number_text(value);
    if (!std::isfinite(value)) fail(at, *text + " is not a finite number");
    if (!range.contains(value)) fail(at, *text + " is outside " + range.shown());
}

void check_zero_or_range(const Pointer& at, double value, const Range& range) {
    if (!std::isfinite(value)) fail(at, number_text(value) + " is not a finite number");
    if (value != 0.0 && !range.contains(value))
        fail(at, number_text(value) + " is outside 0 or " + range.shown());
}

namespace {

void check_finite(const Pointer& at, double value) {
    if (!std::isfinite(value)) fail(at, number_text(value) + " is not a finite number");
}

void check_finite(const Pointer& at, glm::dvec3 v) {
    for (int i = 0; i < 3; ++i) check_finite(at / static_cast<std::size_t>(i), v[i]);
}

void check_colour(const Pointer& at, glm::dvec3 colour) {
    for (int i = 0; i < 3; ++i) check_range(at / static_cast<std::size_t>(i), colour[i], kUnitRange);
}

template <class E>
void check_enum(const Pointer& at, E value, std::span<const EnumName<E>> names) {
    if (!name_of(value, names))
        fail(at, std::to_string(static_cast<int>(value)) + " is not one of " + listed(names));
}

void check_camera(const Pointer& at, const Camera& camera) {
    check_finite(at / "eye", camera.eye);
    check_finite(at / "target", camera.target);
    check_finite(at / "up", camera.up);
    check_finite(at / "fovy_deg", camera.fovy_deg);
    check_finite(at / "near", camera.near);
    check_finite(at / "far", camera.far);
    // Each rule of camera_problem() at the key it is about; camera_problem() stays the last word.
    check_range(at / "fovy_deg", camera.fovy_deg, kFovyRange);
    if (!(camera.near > 0.0)) fail(at / "near", number_text(camera.near) + " is not > 0");
    if (!(camera.far > camera.near))
        fail(at / "far", number_text(camera.far) + " is not above near (" + number_text(camera.near) + ")");
    if (camera.eye == camera.target) fail(at / "eye", "the eye is on the target");
    if (!std::isfinite(glm::length(camera.target - camera.eye)))
        fail(at / "eye", "the eye's distance to the target is not a finite number");
    if (const char* problem = camera_problem(camera)) fail(at / "up", problem);
}

// lowest_near_plane() says why: the depth buffer's precision.
void check_near_precision(const Pointer& at, const Scene& scene) {
    double lowest = lowest_near_plane(scene);
    double far_side = std::ldexp(lowest, 16);
    double digit = std::pow(10.0, std::floor(std::log10(lowest)) - 2.0);
    char rounded[32];  // rounded up to 3 digits, so that the bound shown is the bound checked
    std::snprintf(rounded, sizeof rounded, "%.2e", std::ceil(lowest / digit) * digit);
    Range range{std::strtod(rounded, nullptr), scene.camera.far};
    if (!range.contains(scene.camera.near)) {
        char distance[32];
        std::snprintf(distance, sizeof distance, "%.4g", far_side);
        fail(at, number_text(scene.camera.near) + " is outside " + range.shown() +
                     " (the depth buffer's precision: at least 2^-16 of the object's far side, " + distance +
                     " from the eye)");
    }
}

// Both shapes' settings are checked whatever the shape: the viewer may switch to the other one.
void check_object(const Pointer& at, const ObjectSettings& object) {
    check_enum<Shape>(at / "shape", object.shape, kShapeNames);
    if (object.tessellation != kAutoTessellation)
        check_range(at / "tessellation", object.tessellation, kTessellationRange);
    check_enum<NormalMode>(at / "normals", object.normals, kNormalModeNames);
    check_range(at / "radius", object.radius, kSphereRadiusRange);
    check_range(at / "slices", object.slices, kSlicesRange);
    check_range(at / "stacks", object.stacks, kStacksRange);
}

void check_material(const Pointer& at, const Material& material, LightingModel model) {
    check_colour(at / "ambient", material.ambient);
    check_colour(at / "diffuse", material.diffuse);
    check_colour(at / "specular", material.specular);
    check_range(at / "shininess", material.shininess, kShininessRange);
    check_zero_or_range(at / "shininess", material.shininess, kPositiveShininessRange);
    if (model == LightingModel::fixed_function)
        check_range(at / "shininess", material.shininess, kFixedFunctionShininessRange);
}

void check_lighting(const Pointer& at, const LightingSettings& lighting) {
    check_enum<LightingModel>(at / "model", lighting.model.model, kLightingModelNames);
    check_enum<ShadingRate>(at / "shading", lighting.shading, kShadingRateNames);
    check_enum<AttenuationDistance>(at / "attenuation_distance", lighting.model.attenuation_distance,
                                    kAttenuationDistanceNames);
    check_colour(at / "global_ambient", lighting.model.global_ambient);
}

void check_non_negative(const Pointer& at, double value) {
    check_finite(at, value);
    if (value < 0.0) fail(at, number_text(value) + " is negative");
}

void check_attenuation(const Pointer& at, const Attenuation& attenuation) {
    check_non_negative(at / "constant", attenuation.constant);
    check_non_negative(at / "linear", attenuation.linear);
    check_non_negative(at / "quadratic", attenuation.quadratic);
    check_zero_or_range(at / "constant", attenuation.constant, kAttenuationRange);
    check_zero_or_range(at / "linear", attenuation.linear, kAttenuationRange);
    check_zero_or_range(at / "quadratic", attenuation.quadratic, kAttenuationRange);
    if (attenuation.constant == 0.0 && attenuation.linear == 0.0 && attenuation.quadratic == 0.0)
        fail(at, "constant, linear and quadratic are all 0: the light would be infinitely bright");
}

// Angles are any finite value, kept as given (wrapping them would break exact round trips).
void check_orbit(const Pointer& at, const Orbit& orbit) {
    check_range(at / "radius", orbit.radius, kOrbitRadiusRange);
    check_finite(at / "theta_deg", orbit.theta_deg);
    check_finite(at / "phi_deg", orbit.phi_deg);
}

void check_light(const Pointer& at, const SceneLight& light) {
    check_colour(at / "ambient", light.ambient);
    check_colour(at / "diffuse", light.diffuse);
    check_colour(at / "specular", light.specular);
    check_orbit(at / "orbit", light.orbit);
    check_attenuation(at / "attenuation", light.attenuation);
}

void check_lights(const Pointer& at, const std::vector<SceneLight>& lights) {
    if (lights.size() > kMaxLights)
        fail(at, std::to_string(lights.size()) + " lights, at most " + std::to_string(kMaxLights));
    for (std::size_t i = 0; i < lights.size(); ++i) check_light(at / i, lights[i]);
}

void check_overlays(const Pointer& at, const Overlays& overlays) {
    check_range(at / "normal_length", overlays.normal_length, kNormalLengthRange);
}

}  // namespace

void check_scene(const Scene& scene) {
    Pointer root;
    check_camera(root / "camera", scene.camera);
    check_range(root / "object" / "radius", scene.object.radius, kSphereRadiusRange);
    check_near_precision(root / "camera" / "near", scene);
    check_colour(root / "background", scene.background);
    check_object(root / "object", scene.object);
    check_material(root / "material", scene.material, scene.lighting.model.model);
    check_lighting(root / "lighting", scene.lighting);
    check_lights(root / "lights", scene.lights);
    check_overlays(root / "overlays", scene.overlays);
    check_range(root / "samples", scene.samples, kSamplesRange);
}

}  // namespace phonglab::scene_check
