// The scene file: JSON → Scene with type checks (each key over the default scene's value), then the
// scene's rules (scene_check); Scene → JSON with every key; load and atomic save.
#include "phonglab/core/scene/scene_json.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <memory>

#include <nlohmann/json.hpp>

#include "json_document.h"
#include "json_pretty.h"
#include "phonglab/core/image/atomic_file.h"
#include "scene_check.h"

namespace phonglab {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace scene_check;

// ---- JSON → Scene: types and keys here, values' ranges in scene_check ----

double read_number(const json& value, const Pointer& at) {
    if (!value.is_number()) fail(at, json_preview(value) + " is not a number");
    return value.get<double>();
}

// A JSON integer, or a number written with a fraction that is exactly whole (64.0); not 64.5.
int read_int(const json& value, const Pointer& at, const Range& range) {
    if (!value.is_number()) fail(at, json_preview(value) + " is not an integer");
    double x = value.get<double>();
    if (x != std::trunc(x)) fail(at, json_preview(value) + " is not an integer");
    // An int cannot hold it, so it is outside every integer field's range: say which.
    if (!(x >= INT_MIN && x <= INT_MAX)) check_range(at, x, range, json_preview(value));
    return static_cast<int>(x);
}

bool read_bool(const json& value, const Pointer& at) {
    if (!value.is_boolean()) fail(at, json_preview(value) + " is not a boolean");
    return value.get<bool>();
}

glm::dvec3 read_vec3(const json& value, const Pointer& at) {
    if (!value.is_array() || value.size() != 3)
        fail(at, json_preview(value) + " is not an array of 3 numbers");
    return {read_number(value[0], at / 0u), read_number(value[1], at / 1u), read_number(value[2], at / 2u)};
}

template <class E>
E read_enum(const json& value, const Pointer& at, std::span<const EnumName<E>> names) {
    std::optional<E> named =
        value.is_string() ? value_named(value.get_ref<const std::string&>(), names) : std::nullopt;
    if (!named) fail(at, json_preview(value) + " is not one of " + listed(names));
    return *named;
}

// A key of an object and what to do with its value.
struct Field {
    std::string_view name;
    std::function<void(const json& value, const Pointer& at)> read;
};

// An object whose keys are all among `fields`, each read if present, in the order `fields` lists them.
void read_fields(const json& value, const Pointer& at, std::initializer_list<Field> fields) {
    if (!value.is_object()) fail(at, json_preview(value) + " is not an object");
    for (const auto& item : value.items()) {
        const std::string& key = item.key();
        if (std::any_of(fields.begin(), fields.end(), [&](const Field& f) { return f.name == key; }))
            continue;
        std::string allowed;
        for (const Field& f : fields) allowed += (allowed.empty() ? "" : ", ") + std::string(f.name);
        fail(at / key, "unknown key (allowed: " + allowed + ")");
    }
    for (const Field& field : fields)
        if (auto it = value.find(field.name); it != value.end()) field.read(*it, at / field.name);
}

// Setters for the common kinds of field, so that the tables below read as the file's layout.
Field number_field(std::string_view name, double& target) {
    return {name, [&target](const json& v, const Pointer& at) { target = read_number(v, at); }};
}
Field vec3_field(std::string_view name, glm::dvec3& target) {
    return {name, [&target](const json& v, const Pointer& at) { target = read_vec3(v, at); }};
}
Field int_field(std::string_view name, int& target, const Range& range) {
    return {name, [&target, &range](const json& v, const Pointer& at) { target = read_int(v, at, range); }};
}
Field bool_field(std::string_view name, bool& target) {
    return {name, [&target](const json& v, const Pointer& at) { target = read_bool(v, at); }};
}
template <class E>
Field enum_field(std::string_view name, E& target, std::span<const EnumName<E>> names) {
    return {name, [&target, names](const json& v, const Pointer& at) { target = read_enum(v, at, names); }};
}
template <class T, class Read>
Field nested_field(std::string_view name, T& target, Read read) {
    return {name, [&target, read](const json& v, const Pointer& at) { read(v, at, target); }};
}

void read_camera(const json& value, const Pointer& at, Camera& camera) {
    read_fields(value, at,
                {vec3_field("eye", camera.eye), vec3_field("target", camera.target),
                 vec3_field("up", camera.up), number_field("fovy_deg", camera.fovy_deg),
                 number_field("near", camera.near), number_field("far", camera.far)});
}

// "auto" (kAutoTessellation) or an integer in range: 0 is not a way to write "auto".
Field tessellation_field(int& tessellation) {
    return {"tessellation", [&tessellation](const json& v, const Pointer& at) {
                if (v.is_string() && v.get_ref<const std::string&>() == "auto") {
                    tessellation = kAutoTessellation;
                    return;
                }
                if (!v.is_number()) fail(at, json_preview(v) + " is not an integer or \"auto\"");
                tessellation = read_int(v, at, kTessellationRange);
                check_range(at, tessellation, kTessellationRange);
            }};
}

ordered_json tessellation_json(int tessellation) {
    return tessellation == kAutoTessellation ? ordered_json("auto") : ordered_json(tessellation);
}

void read_object(const json& value, const Pointer& at, ObjectSettings& object) {
    read_fields(
        value, at,
        {enum_field<Shape>("shape", object.shape, kShapeNames), tessellation_field(object.tessellation),
         enum_field<NormalMode>("normals", object.normals, kNormalModeNames),
         number_field("radius", object.radius), int_field("slices", object.slices, kSlicesRange),
         int_field("stacks", object.stacks, kStacksRange)});
}

void read_material(const json& value, const Pointer& at, Material& material) {
    read_fields(value, at,
                {vec3_field("ambient", material.ambient), vec3_field("diffuse", material.diffuse),
                 vec3_field("specular", material.specular), number_field("shininess", material.shininess)});
}

void read_lighting(const json& value, const Pointer& at, LightingSettings& lighting) {
    read_fields(value, at,
                {enum_field<LightingModel>("model", lighting.model.model, kLightingModelNames),
                 enum_field<ShadingRate>("shading", lighting.shading, kShadingRateNames),
                 enum_field<AttenuationDistance>("attenuation_distance", lighting.model.attenuation_distance,
                                                 kAttenuationDistanceNames),
                 vec3_field("global_ambient", lighting.model.global_ambient)});
}

void read_orbit(const json& value, const Pointer& at, Orbit& orbit) {
    read_fields(value, at,
                {number_field("radius", orbit.radius), number_field("theta_deg", orbit.theta_deg),
                 number_field("phi_deg", orbit.phi_deg)});
}

void read_attenuation(const json& value, const Pointer& at, Attenuation& attenuation) {
    read_fields(value, at,
                {number_field("constant", attenuation.constant), number_field("linear", attenuation.linear),
                 number_field("quadratic", attenuation.quadratic)});
}

void read_light(const json& value, const Pointer& at, SceneLight& light) {
    read_fields(value, at,
                {vec3_field("ambient", light.ambient), vec3_field("diffuse", light.diffuse),
                 vec3_field("specular", light.specular), nested_field("orbit", light.orbit, read_orbit),
                 nested_field("attenuation", light.attenuation, read_attenuation)});
}

// Each light starts as the default scene's first light; a file's "lights" replaces the whole list.
void read_lights(const json& value, const Pointer& at, std::vector<SceneLight>& lights) {
    if (!value.is_array()) fail(at, json_preview(value) + " is not an array");
    const SceneLight default_light = default_scene().lights.front();
    lights.assign(value.size(), default_light);
    for (std::size_t i = 0; i < value.size(); ++i) read_light(value[i], at / i, lights[i]);
}

void read_overlays(const json& value, const Pointer& at, Overlays& overlays) {
    read_fields(
        value, at,
        {bool_field("normals", overlays.normals), number_field("normal_length", overlays.normal_length),
         bool_field("light_markers", overlays.light_markers)});
}

Scene read_scene(const json& document) {
    Scene scene = default_scene();
    read_fields(
        document, Pointer{},
        {nested_field("camera", scene.camera, read_camera), vec3_field("background", scene.background),
         nested_field("object", scene.object, read_object),
         nested_field("material", scene.material, read_material),
         nested_field("lighting", scene.lighting, read_lighting),
         nested_field("lights", scene.lights, read_lights),
         nested_field("overlays", scene.overlays, read_overlays),
         int_field("samples", scene.samples, kSamplesRange)});
    return scene;
}

// ---- Scene → JSON ----

ordered_json vec3_json(glm::dvec3 v) {
    return ordered_json::array({v.x, v.y, v.z});
}

template <class E>
std::string name_json(E value, std::span<const EnumName<E>> names) {
    return std::string(name_of(value, names).value());  // check_scene ran first
}

ordered_json light_json(const SceneLight& light) {
    return {{"ambient", vec3_json(light.ambient)},
            {"diffuse", vec3_json(light.diffuse)},
            {"specular", vec3_json(light.specular)},
            {"orbit",
             {{"radius", light.orbit.radius},
              {"theta_deg", light.orbit.theta_deg},
              {"phi_deg", light.orbit.phi_deg}}},
            {"attenuation",
             {{"constant", light.attenuation.constant},
              {"linear", light.attenuation.linear},
              {"quadratic", light.attenuation.quadratic}}}};
}

ordered_json scene_json(const Scene& s) {
    ordered_json lights = ordered_json::array();
    for (const SceneLight& light : s.lights) lights.push_back(light_json(light));
    return {
        {"camera",
         {{"eye", vec3_json(s.camera.eye)},
          {"target", vec3_json(s.camera.target)},
          {"up", vec3_json(s.camera.up)},
          {"fovy_deg", s.camera.fovy_deg},
          {"near", s.camera.near},
          {"far", s.camera.far}}},
        {"background", vec3_json(s.background)},
        {"object",
         {{"shape", name_json<Shape>(s.object.shape, kShapeNames)},
          {"tessellation", tessellation_json(s.object.tessellation)},
          {"normals", name_json<NormalMode>(s.object.normals, kNormalModeNames)},
          {"radius", s.object.radius},
          {"slices", s.object.slices},
          {"stacks", s.object.stacks}}},
        {"material",
         {{"ambient", vec3_json(s.material.ambient)},
          {"diffuse", vec3_json(s.material.diffuse)},
          {"specular", vec3_json(s.material.specular)},
          {"shininess", s.material.shininess}}},
        {"lighting",
         {{"model", name_json<LightingModel>(s.lighting.model.model, kLightingModelNames)},
          {"shading", name_json<ShadingRate>(s.lighting.shading, kShadingRateNames)},
          {"attenuation_distance",
           name_json<AttenuationDistance>(s.lighting.model.attenuation_distance, kAttenuationDistanceNames)},
          {"global_ambient", vec3_json(s.lighting.model.global_ambient)}}},
        {"lights", lights},
        {"overlays",
         {{"normals", s.overlays.normals},
          {"normal_length", s.overlays.normal_length},
          {"light_markers", s.overlays.light_markers}}},
        {"samples", s.samples},
    };
}

// ---- Files ----

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void fail_file(const std::filesystem::path& path, const std::string& why) {
    throw SceneError(path.string() + ": " + why);
}

std::string read_scene_file(const std::filesystem::path& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) fail_file(path, "is a directory, not a scene file");
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) fail_file(path, std::string("cannot open: ") + std::strerror(errno));
    // Read one byte past the limit rather than trust the file's size: pipes and /dev files have none.
    std::string text(kMaxSceneFileBytes + 1, '\0');
    std::size_t size = std::fread(text.data(), 1, text.size(), file.get());
    if (std::ferror(file.get())) fail_file(path, std::string("cannot read: ") + std::strerror(errno));
    if (size > kMaxSceneFileBytes)
        fail_file(path,
                  "larger than " + std::to_string(kMaxSceneFileBytes) + " bytes, too large for a scene file");
    text.resize(size);
    return text;
}

}  // namespace

Scene parse_scene(std::string_view json_text, std::string_view source) {
    try {
        Scene scene = read_scene(parse_json_document(json_text, source));
        check_scene(scene);
        return scene;
    } catch (const Problem& problem) {
        throw SceneError(std::string(source) + ": " + problem.shown());
    }
}

std::vector<std::string> scene_file_pointers(std::string_view json_text) {
    std::vector<std::string> pointers;
    nlohmann::json document = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
    if (document.is_discarded()) return pointers;
    // flatten lists every leaf by its pointer, an empty object or array as null.
    const nlohmann::json leaves = document.flatten();  // kept: items() only refers to it
    for (const auto& [pointer, value] : leaves.items()) pointers.push_back(pointer);
    return pointers;
}

std::string scene_to_json(const Scene& scene) {
    if (std::string problem = scene_problem(scene); !problem.empty())
        throw SceneError("cannot write an invalid scene: " + problem);
    return pretty_json(scene_json(scene)) + "\n";
}

Scene load_scene(const std::filesystem::path& path) {
    return parse_scene(read_scene_file(path), path.string());
}

std::string load_scene_text(const std::filesystem::path& path) {
    return read_scene_file(path);
}

void save_scene(const std::filesystem::path& path, const Scene& scene) {
    if (std::string problem = scene_problem(scene); !problem.empty())
        fail_file(path, "not saved, the scene is invalid: " + problem);
    write_file_atomically(path, scene_to_json(scene));
}

std::string scene_problem(const Scene& scene) {
    try {
        check_scene(scene);
        return {};
    } catch (const Problem& problem) {
        return problem.shown();
    }
}

}  // namespace phonglab
