// The scene checks' pieces: JSON pointers with RFC 6901's escapes, the control characters a message
// must not carry, the range and number texts a message shows, the enum names, and check_scene's
// first problem with its pointer and message for a scene built in code.
#include "catch_compat.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "phonglab/core/scene/scene.h"
#include "scene_check.h"

using namespace phonglab;
using namespace phonglab::scene_check;

namespace {

// The problem `action` throws, or a marker that fails every comparison with a real one.
Problem problem_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const Problem& problem) {
        return problem;
    }
    return {"(none)", "(no problem)"};
}

Problem scene_problem_of(const Scene& scene) {
    return problem_of([&scene] { check_scene(scene); });
}

}  // namespace

TEST_CASE("scene_check Pointer: the root reads / and keys are escaped as RFC 6901 says", "[scene_check]") {
    const Pointer root;
    CHECK(root.shown() == "/");
    CHECK((root / "lights" / std::size_t{2} / "diffuse").shown() == "/lights/2/diffuse");
    // '~' becomes "~0" and '/' becomes "~1", so that a key holding them is one step of the pointer.
    CHECK((root / "a/b").shown() == "/a~1b");
    CHECK((root / "m~n").shown() == "/m~0n");
    CHECK((root / "~1").shown() == "/~01");  // escaped in one pass: the '~' first, not the "~1" again
    CHECK((root / "").shown() == "/");       // the empty key is a step too: "/" under the root
    CHECK((root / "" / "").shown() == "//");
}

TEST_CASE("scene_check printable escapes C0 DEL and C1 controls and keeps other text", "[scene_check]") {
    CHECK(printable("plain text, é and ✓") == "plain text, é and ✓");
    CHECK(printable("\x1b[31mred") == "\\u001b[31mred");  // an escape sequence cannot drive the terminal
    CHECK(printable("a\nb\tc") == "a\\u000ab\\u0009c");   // the message stays on one line
    CHECK(printable("\x7f") == "\\u007f");
    // U+0085 (NEL) and U+009B (CSI) are two bytes in UTF-8, 0xc2 then 0x85 and 0x9b; U+00A0 is not a
    // control and stays.
    CHECK(printable("x\xc2\x85y\xc2\x9b") == "x\\u0085y\\u009b");
    CHECK(printable("\xc2\xa0") == "\xc2\xa0");
    CHECK(printable(std::string("nul\0here", 8)) == "nul\\u0000here");
    // A Problem shows its pointer and message through printable.
    CHECK((Problem{"/k\x1b", "bad\nvalue"}.shown()) == "/k\\u001b: bad\\u000avalue");
}

TEST_CASE("scene_check number_text and Range::shown write numbers as a user would", "[scene_check]") {
    CHECK(number_text(2.0) == "2");
    CHECK(number_text(-3.0) == "-3");
    CHECK(number_text(1.5) == "1.5");
    CHECK(number_text(1e300) == "1e+300");  // whole, but too large to be written as an integer
    CHECK(number_text(0.1) == "0.1");
    CHECK(number_text(std::nan("")) == "nan");
    CHECK(number_text(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(number_text(-std::numeric_limits<double>::infinity()) == "-inf");

    CHECK(kUnitRange.shown() == "[0, 1]");
    CHECK(kOrbitRadiusRange.shown() == "(0, 1000000]");
    CHECK(kFovyRange.shown() == "(0, 180)");
    CHECK(kSlicesRange.shown() == "[3, 239] (gluSphere draws at most 239)");
}

TEST_CASE("scene_check Range::contains keeps each end closed or open as declared", "[scene_check]") {
    CHECK(kUnitRange.contains(0.0));
    CHECK(kUnitRange.contains(1.0));
    CHECK_FALSE(kUnitRange.contains(1.0000000000000002));
    CHECK_FALSE(kOrbitRadiusRange.contains(0.0));  // open at 0
    CHECK(kOrbitRadiusRange.contains(1e6));
    CHECK_FALSE(kFovyRange.contains(180.0));       // open at both ends
    CHECK_FALSE(kFovyRange.contains(0.0));
    CHECK(kFovyRange.contains(179.9));
    CHECK_FALSE(kUnitRange.contains(std::nan("")));  // NaN is in no range
}

TEST_CASE("scene_check check_range and check_zero_or_range name the pointer and say why", "[scene_check]") {
    const Pointer at = Pointer() / "material" / "shininess";
    CHECK_NOTHROW(check_range(at, 0.5, kUnitRange));
    Problem outside = problem_of([&] { check_range(at, 1.5, kUnitRange); });
    CHECK(outside.pointer == "/material/shininess");
    CHECK(outside.message == "1.5 is outside [0, 1]");
    CHECK(problem_of([&] { check_range(at, std::nan(""), kUnitRange); }).message == "nan is not a finite number");
    // The text a caller gives replaces the number's own.
    CHECK(problem_of([&] { check_range(at, 300.0, kUnitRange, "300 pixels"); }).message ==
          "300 pixels is outside [0, 1]");

    CHECK_NOTHROW(check_zero_or_range(at, 0.0, kAttenuationRange));  // 0 is allowed beside the range
    CHECK_NOTHROW(check_zero_or_range(at, 1e-6, kAttenuationRange));
    CHECK(problem_of([&] { check_zero_or_range(at, 1e-7, kAttenuationRange); }).message ==
          "1e-07 is outside 0 or [1e-06, 1000000] (the GPU's float would under- or overflow beyond it)");
}

TEST_CASE("scene_check enum names: each value's name and back and the list a message offers", "[scene_check]") {
    CHECK(name_of<LightingModel>(LightingModel::fixed_function, kLightingModelNames) == "fixed-function");
    CHECK(value_named<Shape>("sphere", kShapeNames) == Shape::sphere);
    CHECK_FALSE(value_named<Shape>("Sphere", kShapeNames));
    CHECK_FALSE(name_of<Shape>(static_cast<Shape>(7), kShapeNames));
    CHECK(listed<LightingModel>(kLightingModelNames) == "\"phong\", \"fixed-function\"");
    CHECK(listed<NormalMode>(kNormalModeNames) == "\"raw\", \"fixed\"");
}

TEST_CASE("check_scene passes the default scene and names the first problem of a bad one", "[scene_check]") {
    CHECK_NOTHROW(check_scene(default_scene()));
    Scene scene = default_scene();
    SECTION("a colour channel above 1") {
        scene.background[1] = 1.5;
        Problem problem = scene_problem_of(scene);
        CHECK(problem.pointer == "/background/1");
        CHECK(problem.message == "1.5 is outside [0, 1]");
    }
    SECTION("fixed-function shininess above GL's 128") {
        scene.lighting.model.model = LightingModel::fixed_function;
        scene.material.shininess = 200.0;
        Problem problem = scene_problem_of(scene);
        CHECK(problem.pointer == "/material/shininess");
        CHECK(problem.message == "200 is outside [0, 128] (GL's limit, and the lighting model is fixed-function)");
        scene.lighting.model.model = LightingModel::phong;  // the same shininess is fine for Phong
        CHECK_NOTHROW(check_scene(scene));
    }
    SECTION("too many lights, and a light that would be infinitely bright") {
        scene.lights.resize(kMaxLights + 1, scene.lights.front());
        CHECK(scene_problem_of(scene).pointer == "/lights");
        CHECK(scene_problem_of(scene).message == "9 lights, at most 8");
        scene.lights.resize(2);
        scene.lights[1].attenuation = {0.0, 0.0, 0.0};
        CHECK(scene_problem_of(scene).pointer == "/lights/1/attenuation");
        CHECK(scene_problem_of(scene).message ==
              "constant, linear and quadratic are all 0: the light would be infinitely bright");
    }
    SECTION("an unnamed enum value and zero samples") {
        scene.object.normals = static_cast<NormalMode>(9);
        CHECK(scene_problem_of(scene).pointer == "/object/normals");
        CHECK(scene_problem_of(scene).message == "9 is not one of \"raw\", \"fixed\"");
        scene.object.normals = NormalMode::fixed;
        scene.samples = 0;
        CHECK(scene_problem_of(scene).pointer == "/samples");
        CHECK(scene_problem_of(scene).message == "0 is outside [1, 256]");
    }
    SECTION("of two problems the one earlier in the file's order is named") {
        scene.samples = 0;            // the file's last key
        scene.background[0] = -0.5;   // before it
        CHECK(scene_problem_of(scene).pointer == "/background/0");
        CHECK(scene_problem_of(scene).message == "-0.5 is outside [0, 1]");
    }
}
