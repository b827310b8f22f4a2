// A scene file edited, not rewritten: the author's keys stay, only what changed is written.
#include <string>

#include "catch_compat.h"

#include "phonglab/core/model/camera.h"
#include "phonglab/core/scene/scene_edit.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab {
namespace {

// A student's scene file of seven lines.
const char* const kStudentFile = R"({
  "object": {"shape": "egg", "tessellation": 48},
  "lights": [
    {"diffuse": [1, 0, 1], "orbit": {"radius": 10, "theta_deg": 60, "phi_deg": 20}},
    {"diffuse": [0.2, 0.4, 1.0], "orbit": {"radius": 10, "theta_deg": 150, "phi_deg": -20}}
  ]
}
)";

int line_count(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("an unchanged scene is written back with the file's own keys only", "[scene_edit]") {
    Scene start = parse_scene(kStudentFile, "student.json");
    std::string text = edited_scene_json(kStudentFile, start, start);
    CHECK(parse_scene(text, "edited") == start);
    CHECK_FALSE(has(text, "material"));
    CHECK_FALSE(has(text, "camera"));
    CHECK_FALSE(has(text, "attenuation"));
    CHECK(line_count(text) < 30);
    CHECK(has(text, "\"diffuse\": [0.2, 0.4, 1.0]"));  // the student's 1.0, not 1
}

TEST_CASE("the file's own numbers keep their spelling beside the changed ones", "[scene_edit]") {
    const char* const file =
        R"({"camera": {"fovy_deg": 45.0}, "lights": [{"orbit": {"radius": 20.0, "theta_deg": 60}}]})";
    Scene start = parse_scene(file, "student.json");
    Scene now = start;
    now.lights[0].orbit.phi_deg = 12.0;
    now.lights[0].orbit.theta_deg = 60.0;  // as it was: the file's integer 60 stays
    std::string text = edited_scene_json(file, start, now);
    CHECK(has(text, "\"fovy_deg\": 45.0"));
    CHECK(has(text, "\"radius\": 20.0"));
    CHECK(has(text, "\"theta_deg\": 60,"));
    CHECK(has(text, "\"phi_deg\": 12\n"));  // a changed number: its shortest form
    CHECK(parse_scene(text, "edited") == now);
}

TEST_CASE("a moved light and a recoloured one write only what changed into the file's layout",
          "[scene_edit]") {
    Scene start = parse_scene(kStudentFile, "student.json");
    Scene now = start;
    now.lights[0].orbit.theta_deg = 15.5;
    now.lights[1].ambient = {0.0, 0.3, 0.0};
    std::string text = edited_scene_json(kStudentFile, start, now);
    CHECK(parse_scene(text, "edited") == now);
    CHECK(has(text, "\"theta_deg\": 15.5"));
    CHECK(has(text, "\"ambient\": [0, 0.3, 0]"));
    CHECK(has(text, "\"tessellation\": 48"));
    CHECK_FALSE(has(text, "material"));
    CHECK_FALSE(has(text, "specular"));
    CHECK(text.find("\"object\"") < text.find("\"lights\""));  // the file's order
}

TEST_CASE("a file without lights or camera gets only the changed ones", "[scene_edit]") {
    const char* const file = R"({"samples": 1})";
    Scene start = parse_scene(file, "short.json");
    Scene now = start;
    now.lights[0].orbit.phi_deg = 42.0;
    now.camera = orbit_camera(now.camera, Orbit{20.0, 120.0, 10.0});
    std::string text = edited_scene_json(file, start, now);
    Scene back = parse_scene(text, "edited");
    CHECK(back.lights == now.lights);
    for (int i = 0; i < 3; ++i) {
        CHECK(back.camera.eye[i] == Approx(now.camera.eye[i]).epsilon(1e-14));
        CHECK(back.camera.up[i] == Approx(now.camera.up[i]).margin(1e-14));
    }
    CHECK(has(text, "\"phi_deg\": 42"));
    CHECK_FALSE(has(text, "material"));
    CHECK_FALSE(has(text, "fovy_deg"));
    CHECK(line_count(text) < 40);
}

TEST_CASE("the default scene saved after a change holds the change only", "[scene_edit]") {
    Scene start = default_scene();
    Scene now = start;
    now.overlays.normals = true;
    std::string text = edited_scene_json("", start, now);
    CHECK(text == "{\n  \"overlays\": {\n    \"normals\": true\n  }\n}\n");
    CHECK(parse_scene(text, "edited") == now);
}

TEST_CASE("numbers are written in their shortest form at 15 significant digits", "[scene_edit]") {
    Scene start = default_scene();
    Scene now = start;
    now.camera.eye = {-11.809800000000001, 0.1 + 0.2, 16.0};
    std::string text = edited_scene_json("{}", start, now);
    CHECK(has(text, "\"eye\": [-11.8098, 0.3, 16]"));
    CHECK_FALSE(has(text, "000000"));
}

TEST_CASE("an invalid scene is refused and nothing is made of it", "[scene_edit]") {
    Scene start = default_scene();
    Scene now = start;
    now.lights[0].diffuse.r = 2.0;
    CHECK_THROWS_AS(edited_scene_json("{}", start, now), SceneError);
}

}  // namespace phonglab
