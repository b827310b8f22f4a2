// The GL renderer's own promises: shader errors with their log, repeatable frames, no needless
// uploads, tiny and long targets.
#include "catch_compat.h"

#include <iostream>

#include "gl/shader_program.h"
#include "gpu_test_support.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {

TEST_CASE("a shader that fails to compile reports its info log", "[gpu]") {
    test::headless();  // a current context
    std::string broken = gl::shader_source({}, {"void main() { gl_Position = undefined_thing; }\n"});
    std::string fine = gl::shader_source({}, {"out vec4 c; void main() { c = vec4(1.0); }\n"});
    try {
        gl::link_program("broken", broken, fine);
        FAIL("a broken shader linked");
    } catch (const gl::GlError& error) {
        std::string message = error.what();
        INFO(message);
        CHECK(message.find("vertex shader of 'broken'") != std::string::npos);
        CHECK(message.find("undefined_thing") != std::string::npos);  // Mesa's log names the identifier
    }
}

TEST_CASE("rendering the same scene twice gives the same bytes", "[gpu]") {
    Scene scene = default_scene();
    scene.overlays.normals = true;
    Image first = test::headless().render(scene, 301, 199);
    Image second = test::headless().render(scene, 301, 199);
    CHECK(first == second);
}

TEST_CASE("a frame that changes nothing uploads nothing", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 64;  // a fixed N: "auto" may pick another N for another camera (its own test)
    test::headless().render(scene, 64, 64);
    std::size_t uploads = test::headless().renderer().mesh_uploads();
    scene.lights[0].orbit.theta_deg += 10.0;  // lights, colours, camera: uniforms only
    scene.material.shininess = 30.0;
    scene.camera.eye.x = 1.0;
    test::headless().render(scene, 64, 64);
    CHECK(test::headless().renderer().mesh_uploads() == uploads);

    scene.object.tessellation = 32;  // a new mesh: one upload
    test::headless().render(scene, 64, 64);
    CHECK(test::headless().renderer().mesh_uploads() == uploads + 1);
    scene.overlays.normals = true;  // the normal lines: one more
    test::headless().render(scene, 64, 64);
    test::headless().render(scene, 64, 64);
    CHECK(test::headless().renderer().mesh_uploads() == uploads + 2);
}

TEST_CASE("1x1 and 4096x64 targets render and match the reference", "[gpu]") {
    Scene scene = default_scene();
    for (auto [w, h] : {std::pair{1, 1}, std::pair{4096, 64}, std::pair{64, 4096}}) {
        Image gpu = test::headless().render(scene, w, h);
        REQUIRE(gpu.width == w);
        REQUIRE(gpu.height == h);
        if (w == 1 && test::context_level() == MatchLevel::conformant) {
            // The whole egg in one pixel: each of its many triangles within the conformant latitude
            // of the centre may be the one drawn there, more outcomes than the reference keeps.
            std::cout << "1x1 at the conformant level: the pixel drawn, its colour not compared\n";
            CHECK(gpu.pixel(0, 0)[3] == 255);
            continue;
        }
        test::MatchResult result =
            test::check_against("size-" + std::to_string(w) + "x" + std::to_string(h), gpu,
                                test::context_reference(scene, w, h));
        INFO(result.report);
        CHECK(result.comparison.matches());
    }
}

TEST_CASE("a target beyond the context's limits is a clear error", "[gpu]") {
    int too_big = test::headless().max_size() + 1;
    CHECK_THROWS_WITH(test::headless().render(default_scene(), too_big, 8), Catch::Matchers::ContainsSubstring("each side must be in [1, "));
    CHECK_THROWS_AS(test::headless().render(default_scene(), 0, 8), gl::GlError);
}

}  // namespace phonglab
