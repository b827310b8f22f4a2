// The sweep's scenes: reproducible, valid, and spread over the whole space they claim to cover.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/sweep/verification_sweep.h"

namespace phonglab {

TEST_CASE("sweep cases are the same for the same seed and index, and differ otherwise", "[sweep]") {
    for (int k = 0; k < 20; ++k) {
        SweepCase a = sweep_case(3, k), b = sweep_case(3, k), other = sweep_case(4, k);
        CHECK(a.scene == b.scene);
        CHECK(a.width == b.width);
        CHECK_FALSE(a.scene == other.scene);
    }
}

TEST_CASE("sweep cases are valid scenes and reach the ends of the space", "[sweep]") {
    int narrow = 0, wide = 0, polar_above = 0, polar_below = 0, touching = 0, far = 0, small = 0, large = 0;
    int no_lights = 0, eight_lights = 0, vertex = 0, fixed_function = 0, shininess_ends = 0,
        attenuation_ends = 0, multisampled = 0, on_surface = 0;
    for (int k = 0; k < 600; ++k) {
        SweepCase c = sweep_case(1, k);
        const Scene& s = c.scene;
        INFO(k << ": " << describe_case(c));
        REQUIRE(scene_problem(s).empty());
        REQUIRE(c.width >= 64);
        REQUIRE(c.width <= 1024);
        REQUIRE(c.height >= 64);
        REQUIRE(c.height <= 1024);
        CHECK_FALSE(camera_inside_object(s));
        glm::dvec3 offset = glm::normalize(s.camera.eye - s.camera.target);
        narrow += s.camera.fovy_deg < 5.0;
        wide += s.camera.fovy_deg > 120.0;
        polar_above += offset.y > std::cos(10.0 * 3.14159265358979 / 180.0);
        polar_below += offset.y < -std::cos(10.0 * 3.14159265358979 / 180.0);
        double gap = distance_to_object(s.object, s.camera.eye);
        touching += gap < 0.05;
        far += gap > 100.0;
        small += std::max(c.width, c.height) < 100;
        large += std::max(c.width, c.height) > 800;
        no_lights += s.lights.empty();
        eight_lights += s.lights.size() == 8;
        vertex += s.lighting.shading == ShadingRate::vertex;
        on_surface += s.lighting.shading == ShadingRate::surface;
        fixed_function += s.lighting.model.model == LightingModel::fixed_function;
        REQUIRE((s.samples == 1 || s.samples == 4));
        multisampled += s.samples == 4;
        shininess_ends += s.material.shininess == 0.0 || s.material.shininess == 1.0;
        for (const SceneLight& light : s.lights)
            attenuation_ends += light.attenuation.constant == 1e-6 || light.attenuation.quadratic == 1e6;
    }
    for (int count : {narrow, wide, polar_above, polar_below, touching, far, small, large, no_lights,
                      eight_lights, shininess_ends, attenuation_ends})
        CHECK(count >= 10);
    CHECK(vertex > 200);
    CHECK(on_surface > 100);  // half of the other half
    CHECK(fixed_function > 200);
    CHECK(multisampled > 200);
    CHECK(multisampled < 400);
}

}  // namespace phonglab

namespace phonglab {

TEST_CASE("two empty images hold only where the exact image is empty too", "[sweep]") {
    Image blank(8, 8), dot(8, 8);
    dot.pixel(3, 3)[3] = 255;
    SweepResult r;
    r.gpu_vs_reference = compare_images(blank, blank);
    REQUIRE(r.gpu_vs_reference.both_empty());
    CHECK_FALSE(r.gpu_vs_reference.matches());
    r.exact_covered = 0;
    CHECK(r.nothing_to_see(r.gpu_vs_reference));
    CHECK(r.matches());
    r.exact_covered = 1;  // the object covers a pixel centre: the renderers should have drawn it
    CHECK_FALSE(r.matches());
    r.exact_covered = 0;
    r.multisampled_vs_reference = compare_images(dot, blank);  // one of them drew, the other not
    CHECK_FALSE(r.matches());
}

}  // namespace phonglab
