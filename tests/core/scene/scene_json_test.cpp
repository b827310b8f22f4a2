// The scene file: the default scene, exact round trips, the exact message for each kind of bad
// input, load and atomic save, and the example scenes in scenes/.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "catch_compat.h"

#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_json.h"
#include "test_files.h"

using namespace phonglab;
using phonglab::test::error_of;
using phonglab::test::FileSizeLimit;
using phonglab::test::read_bytes;
using phonglab::test::TempDir;
using phonglab::test::write_bytes;

namespace Catch {
template <>
struct StringMaker<Scene> {
    static std::string convert(const Scene& scene) {
        std::string problem = scene_problem(scene);
        return problem.empty() ? scene_to_json(scene) : "a scene with a problem: " + problem;
    }
};
}  // namespace Catch

namespace {

const std::filesystem::path kScenesDir = PHONGLAB_SCENES_DIR;

// ---- Random valid scenes, every double with a full 53-bit mantissa ----

class RandomScene {
public:
    explicit RandomScene(std::uint32_t seed) : random_(seed) {}

    Scene next() {
        Scene scene;
        do {
            scene.camera = {
                point(), point(), point(), uniform(1.0, 179.0), uniform(0.02, 1.0), uniform(2.0, 1000.0)};
        } while (camera_problem(scene.camera));
        scene.background = colour();
        scene.object = {coin() ? Shape::egg : Shape::sphere,
                        integer(kMinTessellation, kMaxTessellation),
                        coin() ? NormalMode::raw : NormalMode::fixed,
                        uniform(1e-3, 1e3),
                        integer(3, 239),
                        integer(2, 239)};
        scene.lighting.model = {coin() ? LightingModel::phong : LightingModel::fixed_function,
                                coin() ? AttenuationDistance::light : AttenuationDistance::viewer, colour()};
        scene.lighting.shading = coin() ? ShadingRate::fragment : ShadingRate::vertex;
        double max_shininess = scene.lighting.model.model == LightingModel::phong ? 10000.0 : 128.0;
        scene.material = {colour(), colour(), colour(), uniform(0.0, max_shininess)};
        scene.lights.resize(static_cast<std::size_t>(integer(0, kMaxLights)));
        for (SceneLight& light : scene.lights)
            light = {colour(),
                     colour(),
                     colour(),
                     {uniform(1e-6, 1e6), uniform(-1e4, 1e4), uniform(-1e4, 1e4)},
                     {uniform(0.0, 2.0), uniform(0.0, 1.0), uniform(1e-6, 1.0)}};
        scene.overlays = {coin(), uniform(1e-3, 100.0), coin()};
        return scene;
    }

private:
    std::mt19937_64 random_;

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(random_); }
    bool coin() { return integer(0, 1) == 1; }
    glm::dvec3 colour() { return {uniform(0, 1), uniform(0, 1), uniform(0, 1)}; }
    glm::dvec3 point() { return {uniform(-50, 50), uniform(-50, 50), uniform(-50, 50)}; }
};

}  // namespace

// ---- The default scene ----

TEST_CASE("the default scene is lab 5 finished and passes its own checks", "[scene]") {
    const Scene scene = default_scene();
    CHECK(scene_problem(scene).empty());
    CHECK(scene.object.shape == Shape::egg);
    CHECK(scene.object.normals == NormalMode::fixed);
    CHECK(scene.object.tessellation == kAutoTessellation);  // resolved for each output size
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].diffuse == glm::dvec3(0.8, 0.8, 0.0));  // the seed's yellow light
    CHECK(scene.lights[0].attenuation == Attenuation{1.0, 0.05, 0.001});
    CHECK(scene.lights[1].diffuse == glm::dvec3(0.2, 0.4, 1.0));
}

TEST_CASE("the default lights are 10 from the egg, away from the camera, on opposite sides", "[scene]") {
    const Scene scene = default_scene();
    const glm::dvec3 yellow = light_position(scene.lights[0]);
    const glm::dvec3 blue = light_position(scene.lights[1]);
    CAPTURE(yellow.x, yellow.y, yellow.z, blue.x, blue.y, blue.z);
    // Tolerance: a few ulps of 10 from cos/sin rounding.
    CHECK(std::hypot(yellow.x, yellow.y, yellow.z) == Approx(10.0).epsilon(1e-14));
    CHECK(std::hypot(blue.x, blue.y, blue.z) == Approx(10.0).epsilon(1e-14));
    // A marker at the eye would fill the view: each light at least 5 away from it.
    for (glm::dvec3 light : {yellow, blue}) {
        glm::dvec3 to_eye = scene.camera.eye - light;
        CHECK(std::hypot(to_eye.x, to_eye.y, to_eye.z) > 5.0);
    }
    CHECK(yellow.x > 0.0);
    CHECK(blue.x < 0.0);
    CHECK(yellow.y > 0.0);
    CHECK(blue.y < 0.0);
}

TEST_CASE("light_position is the light's orbit around the origin, in world space", "[scene]") {
    SceneLight light;
    light.orbit = {10.0, 90.0, 0.0};  // the lab's light, on the viewer at (0, 0, 10)
    CHECK(light_position(light) == glm::dvec3(0.0, 0.0, 10.0));
    light.orbit = {2.5, 33.0, -71.0};
    CHECK(light_position(light) == orbit_offset(light.orbit));
}

// ---- Round trips ----

TEST_CASE("the default scene round-trips: to JSON, parse, equal, and to JSON again the same text", "[scene]") {
    const std::string text = scene_to_json(default_scene());
    const Scene parsed = parse_scene(text, "default");
    CHECK(parsed == default_scene());
    CHECK(scene_to_json(parsed) == text);
    CHECK(text.ends_with("}\n"));
    CHECK(text.find("\n  \"camera\": {\n    \"eye\": [0.0, 0.0, 20.0],") !=
          std::string::npos);  // 2-space indent
}

TEST_CASE("random valid scenes round-trip exactly, every double bit for bit", "[scene]") {
    RandomScene random(20261212);
    for (int i = 0; i < 200; ++i) {
        const Scene scene = random.next();
        REQUIRE(scene_problem(scene).empty());
        const std::string text = scene_to_json(scene);
        INFO("scene " << i << ":\n" << text);
        const Scene parsed = parse_scene(text, "random");
        CHECK(parsed == scene);
        CHECK(scene_to_json(parsed) == text);
    }
}

TEST_CASE("hard doubles round-trip exactly and angles are kept as given, not wrapped", "[scene]") {
    Scene scene = default_scene();
    const double tiny = std::numeric_limits<double>::denorm_min();
    for (double angle : {0.1, 1.0 / 3.0, -0.0, tiny, 725.5, -1e300, std::nextafter(180.0, 0.0), 1e17 + 8}) {
        CAPTURE(angle);
        scene.lights[0].orbit.theta_deg = angle;
        scene.lights[0].orbit.phi_deg = -angle;
        scene.material.diffuse = {std::nextafter(1.0, 0.0), tiny, 0.30000000000000004};
        const Scene parsed = parse_scene(scene_to_json(scene), "angles");
        CHECK(parsed == scene);
        CHECK(std::signbit(parsed.lights[0].orbit.theta_deg) == std::signbit(angle));
    }
}

// ---- Missing keys keep the defaults ----

TEST_CASE("an empty object is the default scene, and a missing key keeps the default's value", "[scene]") {
    CHECK(parse_scene("{}", "empty") == default_scene());
    CHECK(parse_scene("  \n{ }\n", "empty") == default_scene());

    Scene expected = default_scene();
    expected.object.shape = Shape::sphere;
    expected.camera.up = {1.0, 1.0, 0.0};
    CHECK(parse_scene(R"({"object": {"shape": "sphere"}, "camera": {"up": [1, 1, 0]}})", "partial") ==
          expected);
}

TEST_CASE("an empty lights array is valid: no lights", "[scene]") {
    const Scene scene = parse_scene(R"({"lights": []})", "dark");
    CHECK(scene.lights.empty());
    CHECK(scene_problem(scene).empty());
    CHECK(parse_scene(scene_to_json(scene), "dark") == scene);
}

TEST_CASE("lights replace the default list, and a light's missing keys take the default light 0's values",
          "[scene]") {
    const Scene scene =
        parse_scene(R"({"lights": [{"diffuse": [0, 1, 0]}, {"orbit": {"phi_deg": 45}}]})", "lights");
    REQUIRE(scene.lights.size() == 2);
    SceneLight green = default_scene().lights[0];
    green.diffuse = {0.0, 1.0, 0.0};
    CHECK(scene.lights[0] == green);
    SceneLight raised = default_scene().lights[0];
    raised.orbit.phi_deg = 45.0;
    CHECK(scene.lights[1] == raised);
}

TEST_CASE("both shapes' keys are allowed whatever the shape", "[scene]") {
    const Scene scene = parse_scene(
        R"({"object": {"shape": "egg", "tessellation": 32, "radius": 5, "slices": 20, "stacks": 7}})",
        "both");
    CHECK(scene.object == ObjectSettings{Shape::egg, 32, NormalMode::fixed, 5.0, 20, 7});
}

TEST_CASE("an integer may be written as an exactly whole number with a fraction", "[scene]") {
    CHECK(
        parse_scene(R"({"object": {"tessellation": 64.0, "slices": 3e0, "stacks": 2.0}})", "whole").object ==
        ObjectSettings{Shape::egg, 64, NormalMode::fixed, 3.0, 3, 2});
}

TEST_CASE("values at the ends of their ranges are accepted", "[scene]") {
    for (const char* text : {
             R"({"material": {"shininess": 128}, "lighting": {"model": "fixed-function"}})",
             R"({"material": {"shininess": 10000}})",
             R"({"material": {"shininess": 0}})",
             R"({"background": [0, 1, -0.0]})",
             R"({"object": {"tessellation": 2}})",
             R"({"object": {"tessellation": 2048}})",
             R"({"object": {"radius": 1000, "slices": 239, "stacks": 239}})",
             R"({"camera": {"near": 0.000382}})",
             R"({"lights": [{"orbit": {"radius": 1e6}}, {"attenuation": {"constant": 0, "linear": 0}}]})",
             R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}]})",
             R"({"overlays": {"normal_length": 100}})",
             R"({"lights": [{"orbit": {"theta_deg": -1e300, "phi_deg": 1e300}}]})",
         }) {
        INFO(text);
        CHECK(error_of(text) == "(no error)");
    }
}

// ---- Bad input: the exact message for each kind ----

TEST_CASE("each kind of bad input gives its exact message", "[scene]") {
    struct Case {
        const char* json;
        const char* message;
    };
    const Case cases[] = {
        // nlohmann refuses a number that overflows a double (out_of_range.406, no position): we give the
        // pointer.
        {R"({"lights": [{}, {"orbit": {"radius": 1e999}}]})",
         "scene.json: /lights/1/orbit/radius: 1e999 is not a finite number"},
        {R"({"background": [0, -1e999, 0]})", "scene.json: /background/1: -1e999 is not a finite number"},
        // Not an object at the top.
        {"[1, 2]", "scene.json: /: [1,2] is not an object"},
        {R"("scene")", "scene.json: /: \"scene\" is not an object"},
        {"null", "scene.json: /: null is not an object"},
        // Wrong types.
        {R"({"object": {"tessellation": "abc"}})",
         "scene.json: /object/tessellation: \"abc\" is not an integer or \"auto\""},
        {R"({"object": {"tessellation": 64.5}})", "scene.json: /object/tessellation: 64.5 is not an integer"},
        {R"({"object": {"slices": true}})", "scene.json: /object/slices: true is not an integer"},
        {R"({"material": {"shininess": "20"}})", "scene.json: /material/shininess: \"20\" is not a number"},
        {R"({"camera": {"eye": [0, 0]}})", "scene.json: /camera/eye: [0,0] is not an array of 3 numbers"},
        {R"({"camera": {"eye": [0, "0", 10]}})", "scene.json: /camera/eye/1: \"0\" is not a number"},
        {R"({"background": null})", "scene.json: /background: null is not an array of 3 numbers"},
        {R"({"camera": 5})", "scene.json: /camera: 5 is not an object"},
        {R"({"lights": {}})", "scene.json: /lights: {} is not an array"},
        {R"({"lights": [{}, 5]})", "scene.json: /lights/1: 5 is not an object"},
        {R"({"overlays": {"normals": 1}})", "scene.json: /overlays/normals: 1 is not a boolean"},
        {R"({"overlays": {"light_markers": "false"}})",
         "scene.json: /overlays/light_markers: \"false\" is not a boolean"},
        // Enums.
        {R"({"lighting": {"model": "blinn"}})",
         "scene.json: /lighting/model: \"blinn\" is not one of \"phong\", \"fixed-function\""},
        {R"({"lighting": {"shading": "gouraud"}})",
         "scene.json: /lighting/shading: \"gouraud\" is not one of \"fragment\", \"vertex\", \"surface\""},
        {R"({"lighting": {"attenuation_distance": 1}})",
         "scene.json: /lighting/attenuation_distance: 1 is not one of \"light\", \"viewer\""},
        {R"({"object": {"shape": "Egg"}})",
         "scene.json: /object/shape: \"Egg\" is not one of \"egg\", \"sphere\""},
        {R"({"object": {"normals": true}})",
         "scene.json: /object/normals: true is not one of \"raw\", \"fixed\""},
        // Unknown keys at every depth, and a repeated key (nlohmann would silently keep the last).
        {R"({"colour": [1, 1, 1]})",
         "scene.json: /colour: unknown key (allowed: camera, background, object, material, lighting, lights, "
         "overlays, samples)"},
        {R"({"object": {"tesselation": 64}})",
         "scene.json: /object/tesselation: unknown key (allowed: shape, tessellation, normals, radius, "
         "slices, stacks)"},
        {R"({"camera": {"fov": 60}})",
         "scene.json: /camera/fov: unknown key (allowed: eye, target, up, fovy_deg, near, far)"},
        {R"({"lights": [{}, {"colour": [1, 0, 0]}]})",
         "scene.json: /lights/1/colour: unknown key (allowed: ambient, diffuse, specular, orbit, "
         "attenuation)"},
        {R"({"lights": [{"orbit": {"radious": 3}}]})",
         "scene.json: /lights/0/orbit/radious: unknown key (allowed: radius, theta_deg, phi_deg)"},
        {R"({"lights": [{"attenuation": {"cubic": 0}}]})",
         "scene.json: /lights/0/attenuation/cubic: unknown key (allowed: constant, linear, quadratic)"},
        {R"({"a/b~c": 1})",  // RFC 6901 escapes in the pointer
         "scene.json: /a~1b~0c: unknown key (allowed: camera, background, object, material, lighting, "
         "lights, overlays, samples)"},
        {R"({"camera": {"near": 1, "near": 2}})", "scene.json: /camera/near: duplicate key"},
        // Colours, every one of them, in [0, 1].
        {R"({"lights": [{}, {"diffuse": [0, 1, 1.5]}]})",
         "scene.json: /lights/1/diffuse/2: 1.5 is outside [0, 1]"},
        {R"({"background": [-0.1, 0, 0]})", "scene.json: /background/0: -0.1 is outside [0, 1]"},
        {R"({"lighting": {"global_ambient": [0.2, 2, 0.2]}})",
         "scene.json: /lighting/global_ambient/1: 2 is outside [0, 1]"},
        {R"({"material": {"specular": [1, 1, 1.0000000000000002]}})",
         "scene.json: /material/specular/2: 1.0000000000000002 is outside [0, 1]"},
        {R"({"lights": [{"ambient": [0, 0, 7]}]})", "scene.json: /lights/0/ambient/2: 7 is outside [0, 1]"},
        // Shininess.
        {R"({"material": {"shininess": -1}})", "scene.json: /material/shininess: -1 is outside [0, 10000]"},
        {R"({"material": {"shininess": 10000.5}})",
         "scene.json: /material/shininess: 10000.5 is outside [0, 10000]"},
        {R"({"material": {"shininess": 128.5}, "lighting": {"model": "fixed-function"}})",
         "scene.json: /material/shininess: 128.5 is outside [0, 128] (GL's limit, and the lighting model is "
         "fixed-function)"},
        // Attenuation.
        {R"({"lights": [{"attenuation": {"constant": 0, "linear": 0, "quadratic": 0}}]})",
         "scene.json: /lights/0/attenuation: constant, linear and quadratic are all 0: the light would be "
         "infinitely "
         "bright"},
        {R"({"lights": [{}, {"attenuation": {"linear": -0.5}}]})",
         "scene.json: /lights/1/attenuation/linear: -0.5 is negative"},
        // Orbit.
        {R"({"lights": [{"orbit": {"radius": 0}}]})",
         "scene.json: /lights/0/orbit/radius: 0 is outside (0, 1000000]"},
        {R"({"lights": [{"orbit": {"radius": 1e7}}]})",
         "scene.json: /lights/0/orbit/radius: 10000000 is outside (0, 1000000]"},
        // The camera.
        {R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})",
         "scene.json: /camera/eye: the eye is on the target"},
        {R"({"camera": {"up": [0, 0, -2]}})", "scene.json: /camera/up: up is parallel to the view direction"},
        {R"({"camera": {"up": [0, 0, 0]}})", "scene.json: /camera/up: up is the zero vector"},
        {R"({"camera": {"near": 0}})", "scene.json: /camera/near: 0 is not > 0"},
        {R"({"camera": {"far": 0.05}})", "scene.json: /camera/far: 0.05 is not above near (0.1)"},
        {R"({"camera": {"fovy_deg": 180}})", "scene.json: /camera/fovy_deg: 180 is outside (0, 180)"},
        // Lights: at most 8.
        {R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})", "scene.json: /lights: 9 lights, at most 8"},
        // The object.
        {R"({"object": {"tessellation": 0}})",
         "scene.json: /object/tessellation: 0 is outside [2, 2048] (the memory cap: the mesh is about 200 MB "
         "at 2048)"},
        {R"({"object": {"tessellation": 1}})",
         "scene.json: /object/tessellation: 1 is outside [2, 2048] (the memory cap: the mesh is about 200 MB "
         "at 2048)"},
        {R"({"object": {"tessellation": 100000}})",
         "scene.json: /object/tessellation: 100000 is outside [2, 2048] (the memory cap: the mesh is about "
         "200 MB at 2048)"},
        {R"({"object": {"tessellation": -1}})",
         "scene.json: /object/tessellation: -1 is outside [2, 2048] (the memory cap: the mesh is about 200 "
         "MB at 2048)"},
        {R"({"object": {"tessellation": 1e10}})",  // beyond an int: still reported against its range
         "scene.json: /object/tessellation: 10000000000.0 is outside [2, 2048] (the memory cap: the mesh is "
         "about 200 MB at 2048)"},
        {R"({"object": {"tessellation": 18446744073709551615}})",
         "scene.json: /object/tessellation: 18446744073709551615 is outside [2, 2048] (the memory cap: the "
         "mesh is about 200 MB at 2048)"},
        {R"({"object": {"slices": 2}})",
         "scene.json: /object/slices: 2 is outside [3, 239] (gluSphere draws at most 239)"},
        {R"({"object": {"stacks": 1}})",
         "scene.json: /object/stacks: 1 is outside [2, 239] (gluSphere draws at most 239)"},
        {R"({"camera": {"near": 1e-6}})",
         "scene.json: /camera/near: 1e-06 is outside [0.000382, 300] (the depth buffer's precision: at least "
         "2^-16 "
         "of the object's far side, 25.01 from the eye)"},
        {R"({"camera": {"near": 1e-3, "far": 1e6, "eye": [0, 0, 2e5]}})",
         "scene.json: /camera/near: 0.001 is outside [3.06, 1000000] (the depth buffer's precision: at least "
         "2^-16 "
         "of the object's far side, 2e+05 from the eye)"},
        {R"({"object": {"slices": 240}})",
         "scene.json: /object/slices: 240 is outside [3, 239] (gluSphere draws at most 239)"},
        {R"({"object": {"stacks": 1024}})",
         "scene.json: /object/stacks: 1024 is outside [2, 239] (gluSphere draws at most 239)"},
        {R"({"object": {"radius": 0}})", "scene.json: /object/radius: 0 is outside (0, 1000]"},
        {R"({"object": {"shape": "egg", "radius": 1001}})",
         "scene.json: /object/radius: 1001 is outside (0, 1000]"},
        // Overlays.
        {R"({"overlays": {"normal_length": 0}})",
         "scene.json: /overlays/normal_length: 0 is outside (0, 100]"},
        {R"({"overlays": {"normal_length": 100.25}})",
         "scene.json: /overlays/normal_length: 100.25 is outside (0, 100]"},
    };
    for (const Case& c : cases) {
        INFO("input: " << c.json);
        CHECK(error_of(c.json) == c.message);
    }
}

// ---- scene_problem: the same checks on a scene built in code ----

TEST_CASE("scene_problem gives the same pointer and message as the file would", "[scene]") {
    struct Case {
        std::function<void(Scene&)> change;
        const char* json;
    };
    const Case cases[] = {
        {[](Scene& s) { s.lights[1].diffuse.z = 1.5; }, R"({"lights": [{}, {"diffuse": [0.2, 0.4, 1.5]}]})"},
        {[](Scene& s) { s.object.tessellation = 1; }, R"({"object": {"tessellation": 1}})"},
        {[](Scene& s) { s.camera.target = s.camera.eye; }, R"({"camera": {"target": [0, 0, 20]}})"},
        {[](Scene& s) {
             s.material.shininess = 200;
             s.lighting.model.model = LightingModel::fixed_function;
         },
         R"({"material": {"shininess": 200}, "lighting": {"model": "fixed-function"}})"},
        {[](Scene& s) { s.lights.resize(9); }, R"({"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})"},
    };
    for (const Case& c : cases) {
        INFO("as a file: " << c.json);
        Scene scene = default_scene();
        c.change(scene);
        const std::string problem = scene_problem(scene);
        CHECK_FALSE(problem.empty());
        CHECK(error_of(c.json) == "scene.json: " + problem);
    }
}

TEST_CASE("scene_problem finds what no file can hold: NaN, infinities, unnamed enum values", "[scene]") {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double inf = std::numeric_limits<double>::infinity();
    Scene scene = default_scene();
    CHECK(scene_problem(scene).empty());

    scene.camera.eye.x = nan;
    CHECK(scene_problem(scene) == "/camera/eye/0: nan is not a finite number");
    scene = default_scene();
    scene.lights[1].orbit.theta_deg = -inf;
    CHECK(scene_problem(scene) == "/lights/1/orbit/theta_deg: -inf is not a finite number");
    scene = default_scene();
    scene.material.shininess = nan;
    CHECK(scene_problem(scene) == "/material/shininess: nan is not a finite number");
    scene = default_scene();
    scene.lights[0].attenuation.quadratic = inf;
    CHECK(scene_problem(scene) == "/lights/0/attenuation/quadratic: inf is not a finite number");
    scene = default_scene();
    scene.object.shape = static_cast<Shape>(7);
    CHECK(scene_problem(scene) == "/object/shape: 7 is not one of \"egg\", \"sphere\"");
}

TEST_CASE("scene_to_json refuses a scene its file could not hold", "[scene]") {
    Scene scene = default_scene();
    scene.background.x = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(scene_to_json(scene), SceneError);
    CHECK_THROWS_WITH(scene_to_json(scene), Catch::Matchers::ContainsSubstring("/background/0: nan is not a finite number"));
}

// ---- Files ----

TEST_CASE("load_scene of a missing file, a directory or a huge file names the path", "[scene]") {
    TempDir dir;
    const std::string missing = (dir / "missing.json").string();
    CHECK_THROWS_WITH(load_scene(missing), missing + ": cannot open: No such file or directory");
    CHECK_THROWS_AS(load_scene(missing), SceneError);
    CHECK_THROWS_WITH(load_scene(dir.path()), dir.path().string() + ": is a directory, not a scene file");

    // Whitespace is valid JSON, so only the size can be wrong.
    const std::string at_limit = std::string(kMaxSceneFileBytes - 2, ' ') + "{}";
    write_bytes(dir / "at_limit.json", at_limit);
    CHECK(load_scene(dir / "at_limit.json") == default_scene());
    write_bytes(dir / "huge.json", " " + at_limit);
    CHECK_THROWS_WITH(
        load_scene(dir / "huge.json"),
        (dir / "huge.json").string() + ": larger than 1048576 bytes, too large for a scene file");
}

TEST_CASE("load_scene's messages name the file as their source", "[scene]") {
    TempDir dir;
    write_bytes(dir / "bad.json", R"({"lights": [{}, {"diffuse": [0, 1, 1.5]}]})");
    CHECK_THROWS_WITH(load_scene(dir / "bad.json"),
                      (dir / "bad.json").string() + ": /lights/1/diffuse/2: 1.5 is outside [0, 1]");
    write_bytes(dir / "syntax.json", "{\n\n  oops\n}");
    CHECK_THROWS_WITH(
        load_scene(dir / "syntax.json"),
        Catch::Matchers::StartsWith((dir / "syntax.json").string() + ": syntax error at line 3, column 3: "));
}

TEST_CASE("save_scene then load_scene gives the scene back, and the file is scene_to_json's text",
          "[scene]") {
    TempDir dir;
    Scene scene = RandomScene(5).next();
    save_scene(dir / "saved.json", scene);
    CHECK(load_scene(dir / "saved.json") == scene);
    CHECK(read_bytes(dir / "saved.json") == scene_to_json(scene));
    scene.lights.clear();
    save_scene(dir / "saved.json", scene);  // over the old one
    CHECK(load_scene(dir / "saved.json") == scene);
    CHECK(dir.names() == std::set<std::string>{"saved.json"});
}

TEST_CASE("a failed save leaves the old file's bytes and no temporary file", "[scene]") {
    TempDir dir;
    const std::string old_bytes = scene_to_json(default_scene());
    write_bytes(dir / "scene.json", old_bytes);
    Scene changed = default_scene();
    changed.lights.resize(8, changed.lights[0]);  // longer than the old file

    SECTION("the write fails midway (a file size limit: root ignores permissions)") {
        FileSizeLimit limit(old_bytes.size() / 2);
        CHECK_THROWS_WITH(save_scene(dir / "scene.json", changed),
                          Catch::Matchers::ContainsSubstring((dir / "scene.json").string()));
    }
    SECTION("the scene is invalid") {
        changed.overlays.normal_length = 0.0;
        CHECK_THROWS_WITH(
            save_scene(dir / "scene.json", changed),
            (dir / "scene.json").string() +
                ": not saved, the scene is invalid: /overlays/normal_length: 0 is outside (0, 100]");
    }
    CHECK(read_bytes(dir / "scene.json") == old_bytes);
    CHECK(dir.names() == std::set<std::string>{"scene.json"});
}

TEST_CASE("saving onto a directory or under a regular file fails and changes nothing", "[scene]") {
    TempDir dir;
    std::filesystem::create_directory(dir / "a_directory");
    CHECK_THROWS_AS(save_scene(dir / "a_directory", default_scene()), std::runtime_error);
    CHECK(std::filesystem::is_empty(dir / "a_directory"));
    write_bytes(dir / "a_file", "plain");
    CHECK_THROWS_WITH(save_scene(dir / "a_file" / "scene.json", default_scene()),
                      Catch::Matchers::ContainsSubstring((dir / "a_file" / "scene.json").string()));
    CHECK(read_bytes(dir / "a_file") == "plain");
    CHECK(dir.names() == std::set<std::string>{"a_directory", "a_file"});
}

// ---- The example scenes ----

TEST_CASE("every example scene loads and passes scene_problem", "[scene]") {
    std::set<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(kScenesDir)) {
        if (entry.path().extension() != ".json") continue;
        found.insert(entry.path().filename());
        INFO(entry.path());
        Scene scene;
        CHECK_NOTHROW(scene = load_scene(entry.path()));
        CHECK(scene_problem(scene).empty());
    }
    for (const char* name : {"default-lab5.json", "lab-sample-sphere.json", "raw-normals.json",
                             "normals-shown.json", "four-lights.json"})
        CHECK(found.count(name) == 1);
}

TEST_CASE("scenes/default-lab5.json is the default scene, written out", "[scene]") {
    CHECK(load_scene(kScenesDir / "default-lab5.json") == default_scene());
    CHECK(read_bytes(kScenesDir / "default-lab5.json") == scene_to_json(default_scene()));
}

TEST_CASE("scenes/lab-sample-sphere.json is the lab's sample program", "[scene]") {
    const Scene scene = load_scene(kScenesDir / "lab-sample-sphere.json");
    CHECK(scene.object.shape == Shape::sphere);
    CHECK(scene.object.radius == 3.0);
    CHECK(scene.object.slices == 10);
    CHECK(scene.object.stacks == 10);
    CHECK(scene.lighting.shading == ShadingRate::vertex);
    CHECK(scene.lighting.model.model == LightingModel::fixed_function);
    REQUIRE(scene.lights.size() == 1);
    // Light and viewer both at (0, 0, 10), as in the lab; so no marker, which would fill the view.
    CHECK(light_position(scene.lights[0]) == scene.camera.eye);
    CHECK(scene.lights[0].diffuse == default_scene().lights[0].diffuse);
    CHECK_FALSE(scene.overlays.light_markers);
}

TEST_CASE("the other example scenes show what their names say", "[scene]") {
    const Scene raw = load_scene(kScenesDir / "raw-normals.json");
    CHECK(raw.object.shape == Shape::egg);
    CHECK(raw.object.normals == NormalMode::raw);

    const Scene shown = load_scene(kScenesDir / "normals-shown.json");
    CHECK(shown.object.shape == Shape::egg);
    CHECK(shown.overlays.normals);
    CHECK(shown.object.tessellation == 16);

    const Scene four = load_scene(kScenesDir / "four-lights.json");
    CHECK(four.object.shape == Shape::egg);
    REQUIRE(four.lights.size() == 4);
    std::set<std::vector<double>> colours;
    for (const SceneLight& light : four.lights)
        colours.insert({light.diffuse.x, light.diffuse.y, light.diffuse.z});
    CHECK(colours.size() == 4);
}

// The precision contract: what the GPU's float cannot carry as the reference's double does is refused.
TEST_CASE("attenuation and shininess the float path cannot carry are refused, 0 and the range ends pass",
          "[scene]") {
    for (const char* text : {
             R"({"lights": [{"attenuation": {"constant": 1e-6, "linear": 1e6, "quadratic": 0}}]})",
             R"({"lights": [{"attenuation": {"constant": 1e6, "linear": 0, "quadratic": 1e-6}}]})",
             R"({"material": {"shininess": 1e-6}})",
         }) {
        INFO(text);
        CHECK(error_of(text) == "(no error)");
    }
    const std::string attenuation = " is outside 0 or [1e-06, 1000000] (the GPU's float would under- or overflow beyond it)";
    CHECK(error_of(R"({"lights": [{"attenuation": {"constant": 1e-300, "quadratic": 1e-300}}]})") ==
          "scene.json: /lights/0/attenuation/constant: 1e-300" + attenuation);
    CHECK(error_of(R"({"lights": [{}, {"attenuation": {"linear": 2e6}}]})") ==
          "scene.json: /lights/1/attenuation/linear: 2000000" + attenuation);
    CHECK(error_of(R"({"lights": [{"attenuation": {"quadratic": 1e-7}}]})") ==
          "scene.json: /lights/0/attenuation/quadratic: 1e-07" + attenuation);
    CHECK(error_of(R"({"material": {"shininess": 1e-300}})") ==
          "scene.json: /material/shininess: 1e-300 is outside 0 or [1e-06, 10000] (the GPU's float reads less as 0)");
}
