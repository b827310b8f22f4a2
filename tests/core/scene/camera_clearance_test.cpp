// What a scene shows with the eye at the surface: nothing of the object with the eye inside it, for
// the reference and the exact renderer alike, and a line wherever the near plane is not clear of it.
#include "catch_compat.h"

#include <glm/geometric.hpp>

#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/model/mesh.h"
#include "phonglab/core/render/reference_renderer.h"

using namespace phonglab;

namespace {

std::size_t covered(const Image& image) {
    std::size_t count = 0;
    for (std::size_t k = 3; k < image.rgba.size(); k += 4) count += image.rgba[k] > 0;
    return count;
}

// A random view of the sweep's: the eye 0.0015 inside the egg's lower cap, looking up its axis with
// a near plane of 0.05, nearly parallel to the cap; the mesh's flatter cap leaves the eye outside it.
Scene eye_at_the_lower_cap() {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.overlays.normals = false;
    scene.camera.eye = {-0.20, -4.93, 0.85};
    scene.camera.fovy_deg = 15.0;
    scene.camera.near = 0.05;
    return scene;
}

constexpr int kWidth = 236, kHeight = 250;

}  // namespace

TEST_CASE("the eye at the lower cap: the reference and the exact image both show the background alone",
          "[clearance]") {
    Scene scene = eye_at_the_lower_cap();
    CHECK(camera_inside_object(scene));
    CHECK_FALSE(near_plane_clear(scene, kWidth, kHeight));
    CHECK(covered(render_exact(scene, kWidth, kHeight)) == 0);
    CHECK(covered(render_reference(scene, kWidth, kHeight).image) == 0);
    using Catch::Matchers::ContainsSubstring;
    CHECK_THAT(near_plane_warning(scene, kWidth, kHeight),
               ContainsSubstring("inside the object") && ContainsSubstring("nothing of it is drawn"));
}

TEST_CASE("the same view with the near plane just clear of the egg draws it in both", "[clearance]") {
    // The check above would pass on renderers that never draw: here they must.
    Scene scene = eye_at_the_lower_cap();
    glm::dvec3 direction = glm::normalize(scene.camera.eye - scene.camera.target);
    double aspect = static_cast<double>(kWidth) / kHeight;
    scene.camera.eye = scene.camera.target +
                       1.001 * closest_camera_distance(scene, scene.camera.target, direction, aspect) * direction;
    CHECK(near_plane_clear(scene, kWidth, kHeight));
    CHECK(near_plane_warning(scene, kWidth, kHeight).empty());
    CHECK(covered(render_exact(scene, kWidth, kHeight)) == kWidth * kHeight);
    CHECK(covered(render_reference(scene, kWidth, kHeight).image) == kWidth * kHeight);
}

TEST_CASE("an eye outside the object whose near plane reaches it: drawn clipped and the line says so",
          "[clearance]") {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.overlays.normals = false;
    scene.camera.near = 0.2;
    const double reach = near_plane_reach(scene.camera, 1.0);
    glm::dvec3 side(0.0, 0.0, 1.0);
    double gap = 0.5 * reach;  // outside, closer than the near plane's corners
    scene.camera.eye = (closest_camera_distance(scene, glm::dvec3(0.0), side, 1.0) - 1.01 * reach + gap) * side;
    REQUIRE(distance_to_object(scene.object, scene.camera.eye) > 0.0);
    CHECK_FALSE(camera_inside_object(scene));
    CHECK_FALSE(near_plane_clear(scene, 64, 64));
    // The near plane lies inside the surface everywhere: GL's clip and the exact renderer's rays,
    // which start at the near plane, leave nothing of it. The mesh lies inside the surface by its
    // sagitta, so only a fine one is clipped alike (a coarse one is clipped less: the line's warning).
    scene.object.tessellation = 512;
    CHECK(covered(render_exact(scene, 64, 64)) == 0);
    CHECK(covered(render_reference(scene, 64, 64).image) == 0);
    scene.camera.eye *= 1.05;  // clear of it the same view draws the egg in both
    CHECK(covered(render_exact(scene, 64, 64)) == 64 * 64);
    CHECK(covered(render_reference(scene, 64, 64).image) == 64 * 64);
    using Catch::Matchers::ContainsSubstring;
    scene.camera.eye /= 1.05;
    CHECK_THAT(near_plane_warning(scene, 64, 64),
               ContainsSubstring("the near plane reaches the object") && ContainsSubstring("clipped"));
}
