// The ray-cast object (render --backend ray-cast) against the exact image it approximates: the auto N's
// error target (outline within ½ px, mean ≤ 1/255) in views from the default to the poles and close
// up; and proof that the check fails when the surface is wrong. It draws with no mesh at all, and its
// depth is the surface's, which the normal lines test against.
#include "catch_compat.h"

#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/model/orbit.h"
#include "phonglab/core/render/exact_renderer.h"

namespace phonglab {
namespace {

Image ray_cast(const Scene& scene, int width, int height) {
    gl::Renderer& renderer = test::headless().renderer();
    renderer.set_object_drawing(gl::ObjectDrawing::ray_cast);
    Image image = test::headless().render(scene, width, height);
    renderer.set_object_drawing(gl::ObjectDrawing::mesh);
    return image;
}

Scene plain(double theta, double phi, double distance) {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.camera = orbit_camera(scene.camera, {distance, theta, phi});
    return scene;
}

RenderError against_exact(const Image& image, const Scene& exact_scene, int width, int height) {
    return render_error(image, render_exact(exact_scene, width, height),
                        exact_outline_distance(exact_scene, width, height));
}

bool meets_target(const RenderError& e) {
    return e.silhouette_max && *e.silhouette_max <= ErrorTarget{}.max_silhouette_deviation &&
           e.mean <= ErrorTarget{}.max_mean;
}

std::size_t pixels_of(const Image& image, glm::dvec3 colour) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        count += image.rgba[i] == static_cast<int>(colour.r * 255.0 + 0.5) &&
                 image.rgba[i + 1] == static_cast<int>(colour.g * 255.0 + 0.5) &&
                 image.rgba[i + 2] == static_cast<int>(colour.b * 255.0 + 0.5);
    return count;
}

}  // namespace

TEST_CASE("ray-cast: within the auto N's target of the exact image, from the default view to the poles",
          "[gpu][ray-cast]") {
    struct View {
        const char* name;
        Scene scene;
    };
    Scene sphere = plain(30.0, 20.0, 12.0);
    sphere.object.shape = Shape::sphere;
    Scene raw = plain(10.0, 15.0, 14.0);
    raw.object.normals = NormalMode::raw;
    std::vector<View> views = {{"default", plain(90.0, 0.0, 10.0)},
                               {"above the top pole, close", plain(20.0, 89.0, 6.5)},
                               {"below the bottom pole", plain(-40.0, -80.0, 9.0)},
                               {"grazing the side, close", plain(90.0, 5.0, 5.2)},
                               {"far", plain(45.0, 30.0, 200.0)},
                               {"the sphere", sphere},
                               {"raw normals", raw}};
    for (const View& v : views) {
        RenderError e = against_exact(ray_cast(v.scene, 320, 240), v.scene, 320, 240);
        CAPTURE(v.name, e.silhouette_max.value_or(-1.0), e.mean, e.covered_both);
        CHECK(e.covered_both > 0);
        CHECK(meets_target(e));
    }
}

TEST_CASE("ray-cast: the check fails on an egg 1 % too large, and on normals flipped on one half",
          "[gpu][ray-cast]") {
    Scene scene = plain(90.0, 0.0, 10.0);
    CHECK(meets_target(against_exact(ray_cast(scene, 320, 320), scene, 320, 320)));
    Scene larger = scene;  // the same egg through a 1 % narrower lens: 1 % larger on the screen
    larger.camera.fovy_deg *= 0.99;
    RenderError scaled = against_exact(ray_cast(larger, 320, 320), scene, 320, 320);
    CAPTURE(scaled.silhouette_max.value_or(-1.0));
    CHECK_FALSE(meets_target(scaled));
    Scene flipped = scene;  // raw normals point inward on the half z > 0, the half this eye sees
    flipped.object.normals = NormalMode::raw;
    RenderError wrong = against_exact(ray_cast(flipped, 320, 320), scene, 320, 320);
    CAPTURE(wrong.mean);
    CHECK(wrong.mean > 10.0 * ErrorTarget{}.max_mean);
}

TEST_CASE("ray-cast: no mesh uploaded, and normal lines hidden where the surface hides them", "[gpu][ray-cast]") {
    HeadlessRenderer& headless = test::headless();
    Scene scene = plain(90.0, 0.0, 10.0);
    scene.object.tessellation = 40;  // a mesh the renderer has not drawn before
    std::size_t uploads = headless.renderer().mesh_uploads();
    ray_cast(scene, 256, 256);
    CHECK(headless.renderer().mesh_uploads() == uploads);
    // The lines of the egg's far side are behind its front surface: drawn at the box's depth they
    // would show; at the surface's they are hidden as they are behind the mesh.
    scene.overlays.normals = true;
    std::size_t cast_lines = pixels_of(ray_cast(scene, 256, 256), kNormalLineColour);
    std::size_t mesh_lines = pixels_of(headless.render(scene, 256, 256), kNormalLineColour);
    CAPTURE(cast_lines, mesh_lines);
    CHECK(cast_lines > 0);
    CHECK(cast_lines < mesh_lines + mesh_lines / 20);
    CHECK(cast_lines + cast_lines / 20 > mesh_lines);
}

}  // namespace phonglab
