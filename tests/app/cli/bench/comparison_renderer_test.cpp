// The bench's comparison renderers draw what they say: every way of drawing the lit object gives
// the image phonglab's renderer draws, and cluster culling leaves out triangles without changing a pixel.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "app/cli/bench/comparison_renderer.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

using bench::DrawOptions;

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
    bench::ComparisonRenderer comparison(test::headless());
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
        comparison.set_draw_options({.cull_clusters = false});
        Image everything = comparison.render(scene, 240, 200);
        std::size_t all = comparison.object_indices_sent();
        Image culled = test::headless().render(scene, 240, 200);  // phonglab's renderer: clusters culled
        CAPTURE(view.name, all, renderer.object_indices_sent());
        CHECK(culled == everything);
        if (view.shape == Shape::egg && view.tessellation >= 64)
            CHECK(renderer.object_indices_sent() < 0.7 * all);
    }
}

TEST_CASE("draw options: every way of drawing the lit object draws the same image", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 32;
    scene.lights.push_back(scene.lights[0]);  // three lights: the one program loops over them at run time
    scene.lights[2].orbit.theta_deg = -40.0;
    bench::ComparisonRenderer comparison(test::headless());
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
        for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
            scene.lighting.shading = rate;
            scene.lighting.model.model = model;
            Image frame = test::headless().render(scene, 200, 200);  // phonglab's renderer
            // The same triangles in the same order through the same program: the same bytes.
            for (DrawOptions same : {DrawOptions{}, DrawOptions{.cull_clusters = false},
                                     DrawOptions{.indexed = false}, DrawOptions{.upload_every_frame = true},
                                     DrawOptions{.indexed = false, .upload_every_frame = true}}) {
                comparison.set_draw_options(same);
                CHECK(comparison.render(scene, 200, 200) == frame);
            }
            // Back faces behind the front ones, or the generic program's float rounding: a match.
            for (DrawOptions matching : {DrawOptions{.cull_back_faces = false},
                                         DrawOptions{.one_program = true}, DrawOptions::plain()}) {
                comparison.set_draw_options(matching);
                Image other = comparison.render(scene, 200, 200);
                test::MatchResult result = test::check_against("draw options", other, frame);
                CAPTURE(rate == ShadingRate::vertex, model == LightingModel::phong, matching.cull_back_faces,
                        matching.indexed, matching.one_program);
                INFO(result.report);
                CHECK(result.comparison.matches());
            }
        }
}

TEST_CASE("draw options: the plain renderer uploads its mesh once, unless told to upload every frame",
          "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 24;
    bench::ComparisonRenderer comparison(test::headless());
    comparison.set_draw_options(DrawOptions::plain());
    comparison.render(scene, 64, 64);
    std::size_t uploads = comparison.mesh_uploads();
    comparison.render(scene, 64, 64);
    CHECK(comparison.mesh_uploads() == uploads);
    comparison.set_draw_options({.upload_every_frame = true});
    comparison.render(scene, 64, 64);
    comparison.render(scene, 64, 64);
    CHECK(comparison.mesh_uploads() == uploads + 2);
    comparison.set_draw_options({});
    comparison.render(scene, 64, 64);
    CHECK(comparison.mesh_uploads() == uploads + 2);
}

TEST_CASE("draw options: a flat colour draws one colour", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 32;
    scene.material.diffuse = {0.2, 0.6, 1.0};
    bench::ComparisonRenderer comparison(test::headless());
    comparison.set_draw_options({.cull_back_faces = true, .flat_colour = true});
    scene.overlays.light_markers = false;
    Image flat = comparison.render(scene, 200, 200);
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
    comparison.set_draw_options({});
    CHECK(comparison.render(scene, 200, 200) != flat);  // and lit again with the options back
}

}  // namespace phonglab
