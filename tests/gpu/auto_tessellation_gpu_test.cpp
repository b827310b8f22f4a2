// The GL renderer with "auto" tessellation and the bench's draw options: it draws the N the CPU
// reference resolves, uploads again only when that N changes, meets the error target against the
// exact image; culling off and a flat colour draw what they say.
#include <catch2/catch.hpp>

#include "gpu_test_support.h"
#include "phonglab/core/auto_tessellation.h"
#include "phonglab/core/exact_renderer.h"
#include "phonglab/core/reference_renderer.h"
#include "phonglab/core/render_error.h"

namespace phonglab {

TEST_CASE("auto: the GPU draws the N the reference resolves, and the images match", "[gpu][auto]") {
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
        for (auto [w, h] : {std::pair{256, 256}, std::pair{301, 199}}) {
            Scene scene = default_scene();
            scene.lighting.shading = rate;
            Image gpu = test::headless().render(scene, w, h);
            CAPTURE(rate == ShadingRate::vertex, w, h);
            CHECK(test::headless().renderer().drawn_tessellation() ==
                  resolved_object(scene, w, h).tessellation);
            test::MatchResult result =
                test::check_against("auto-" + std::to_string(w) + "x" + std::to_string(h) +
                                        (rate == ShadingRate::vertex ? "-vertex" : "-fragment"),
                                    gpu, render_reference(scene, w, h).image);
            INFO(result.report);
            CHECK(result.comparison.matches());
        }
}

TEST_CASE("auto: a mesh is uploaded again only when the resolved N changes", "[gpu][auto]") {
    Scene scene = default_scene();
    gl::Renderer& renderer = test::headless().renderer();
    test::headless().render(scene, 200, 200);
    std::size_t uploads = renderer.mesh_uploads();
    int n = renderer.drawn_tessellation();
    test::headless().render(scene, 200, 200);  // the same: nothing
    CHECK(renderer.mesh_uploads() == uploads);
    scene.lights[0].orbit.theta_deg += 1.0;  // a light nudged: the N stays, so no upload
    REQUIRE(resolved_object(scene, 200, 200).tessellation == n);
    test::headless().render(scene, 200, 200);
    CHECK(renderer.mesh_uploads() == uploads);
    test::headless().render(scene, 800, 800);  // four times the pixels: a finer N, one upload
    CHECK(renderer.drawn_tessellation() > n);
    CHECK(renderer.mesh_uploads() == uploads + 1);
}

TEST_CASE("auto: the GPU image meets the error target against the exact image", "[gpu][auto]") {
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex}) {
        Scene scene = default_scene();
        scene.overlays.light_markers = false;
        scene.lighting.shading = rate;
        RenderError error =
            render_error(test::headless().render(scene, 320, 320), render_exact(scene, 320, 320),
                         exact_outline_distance(scene, 320, 320));
        CAPTURE(rate == ShadingRate::vertex, error.silhouette_max.value_or(-1.0), error.mean);
        CHECK(meets(error));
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
