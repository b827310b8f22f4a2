// The bench's draw options draw what they say: every way of drawing the lit object gives the same
// image, and cluster culling leaves out triangles without changing a pixel.
#include <catch2/catch.hpp>

#include "gpu_test_support.h"
#include "phonglab/core/scene.h"

namespace phonglab {

TEST_CASE("draw options: cluster culling sends fewer triangles and changes no pixel", "[gpu]") {
    struct View {
        const char* name;
        Shape shape;
        int tessellation;
        glm::dvec3 eye, up;
    };
    const View views[] = {
        {"default N=3", Shape::egg, 3, {0, 0, 20}, {0, 1, 0}},
        {"default N=16", Shape::egg, 16, {0, 0, 20}, {0, 1, 0}},
        {"default N=64", Shape::egg, 64, {0, 0, 20}, {0, 1, 0}},
        {"default N=256", Shape::egg, 256, {0, 0, 20}, {0, 1, 0}},
        {"close-up N=64", Shape::egg, 64, {1, 2, 7}, {0, 1, 0}},
        {"far N=128", Shape::egg, 128, {-40, 10, 90}, {0, 1, 0}},
        {"over the pole N=64", Shape::egg, 64, {0, 25, 0.5}, {0, 0, -1}},
        {"under the pole N=57", Shape::egg, 57, {0.3, -25, 0}, {0, 0, 1}},
        {"sphere", Shape::sphere, 0, {0, 0, 20}, {0, 1, 0}},
    };
    gl::Renderer& renderer = test::headless().renderer();
    for (const View& view : views) {
        Scene scene = default_scene();
        scene.object.shape = view.shape;
        if (view.tessellation > 0) scene.object.tessellation = view.tessellation;
        scene.object.slices = 60;
        scene.object.stacks = 40;
        scene.camera.eye = view.eye;
        scene.camera.up = view.up;
        scene.overlays.normals = true;
        renderer.set_draw_options({.cull_clusters = false});
        Image everything = test::headless().render(scene, 240, 200);
        std::size_t all = renderer.object_indices_sent();
        renderer.set_draw_options({});
        Image culled = test::headless().render(scene, 240, 200);
        CAPTURE(view.name, all, renderer.object_indices_sent());
        CHECK(culled == everything);
        if (view.shape == Shape::egg && view.tessellation >= 64) CHECK(renderer.object_indices_sent() < 0.7 * all);
    }
}

TEST_CASE("draw options: every way of drawing the lit object draws the same image", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 32;
    scene.lights.push_back(scene.lights[0]);  // three lights: the one program loops over them at run time
    scene.lights[2].orbit.theta_deg = -40.0;
    gl::Renderer& renderer = test::headless().renderer();
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
        for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
            scene.lighting.shading = rate;
            scene.lighting.model.model = model;
            renderer.set_draw_options({});
            Image frame = test::headless().render(scene, 200, 200);
            // The same triangles in the same order through the same program: the same bytes.
            for (gl::DrawOptions same : {gl::DrawOptions{.indexed = false}, gl::DrawOptions{.upload_every_frame = true},
                                         gl::DrawOptions{.indexed = false, .upload_every_frame = true}}) {
                renderer.set_draw_options(same);
                CHECK(test::headless().render(scene, 200, 200) == frame);
            }
            // Back faces behind the front ones, or the generic program's float rounding: a match.
            for (gl::DrawOptions matching : {gl::DrawOptions{.cull_back_faces = false},
                                             gl::DrawOptions{.one_program = true}, gl::DrawOptions::plain()}) {
                renderer.set_draw_options(matching);
                Image other = test::headless().render(scene, 200, 200);
                test::MatchResult result = test::check_against("draw options", other, frame);
                CAPTURE(rate == ShadingRate::vertex, model == LightingModel::phong, matching.cull_back_faces,
                        matching.indexed, matching.one_program);
                INFO(result.report);
                CHECK(result.comparison.matches());
            }
        }
    renderer.set_draw_options({});
}

TEST_CASE("draw options: the plain renderer uploads its mesh once, unless told to upload every frame", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 24;
    gl::Renderer& renderer = test::headless().renderer();
    renderer.set_draw_options(gl::DrawOptions::plain());
    test::headless().render(scene, 64, 64);
    std::size_t uploads = renderer.mesh_uploads();
    test::headless().render(scene, 64, 64);
    CHECK(renderer.mesh_uploads() == uploads);
    renderer.set_draw_options({.upload_every_frame = true});
    test::headless().render(scene, 64, 64);
    test::headless().render(scene, 64, 64);
    CHECK(renderer.mesh_uploads() == uploads + 2);
    renderer.set_draw_options({});
    test::headless().render(scene, 64, 64);
    CHECK(renderer.mesh_uploads() == uploads + 2);
}

TEST_CASE("draw options: a flat colour draws one colour", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 32;
    scene.material.diffuse = {0.2, 0.6, 1.0};
    gl::Renderer& renderer = test::headless().renderer();
    renderer.set_draw_options({.cull_back_faces = true, .flat_colour = true});
    scene.overlays.light_markers = false;
    Image flat = test::headless().render(scene, 200, 200);
    renderer.set_draw_options({});
    int covered = 0;
    for (int y = 0; y < flat.height; ++y)
        for (int x = 0; x < flat.width; ++x) {
            const std::uint8_t* p = flat.pixel(x, y);
            if (p[3] == 0) continue;
            ++covered;
            CAPTURE(x, y);
            REQUIRE(int{p[0]} == 51);
            REQUIRE(int{p[1]} == 153);
            REQUIRE(int{p[2]} == 255);
        }
    CHECK(covered > 1000);
    CHECK(test::headless().render(scene, 200, 200) != flat);  // and the options are back to lit
}

}  // namespace phonglab
