// inspect_pixel on the default scene: the background pixel it reports as none, the centre pixel's
// mesh point beside the analytic hit worked out by hand, the per-vertex weights that make up the
// point and the colour, and the error for a pixel outside the image. (tests/app/cli/inspect_test.sh
// checks the `inspect` command end to end.)
#include "catch_compat.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/pixel_inspection.h"
#include "phonglab/core/scene/scene.h"

using namespace phonglab;
using Catch::Matchers::Message;

namespace {

// The default camera (0, 0, 20) looks down −z; an odd size puts pixel (50, 50)'s centre on the axis.
constexpr int kSize = 101, kCentre = 50;

Scene plain_scene(ShadingRate shading) {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.lighting.shading = shading;
    return scene;
}

}  // namespace

TEST_CASE("inspect_pixel refuses a pixel outside the image and reports none for the background",
          "[inspect]") {
    const Scene scene = plain_scene(ShadingRate::fragment);
    for (auto [x, row] : {std::pair{-1, 0}, std::pair{0, -1}, std::pair{kSize, 0}, std::pair{0, kSize}}) {
        CAPTURE(x, row);
        CHECK_THROWS_MATCHES(inspect_pixel(scene, kSize, kSize, x, row), std::invalid_argument,
                             Message("inspect_pixel: the pixel is outside the image"));
    }
    CHECK_FALSE(inspect_pixel(scene, kSize, kSize, 0, 0));  // the corner sees only the background
    CHECK(inspect_pixel(scene, kSize, kSize, kSize - 1, kSize - 1) == std::nullopt);
}

TEST_CASE("inspect_pixel at the centre: the mesh point near the analytic hit on the equator", "[inspect]") {
    const Scene scene = plain_scene(ShadingRate::fragment);
    std::optional<PixelInspection> p = inspect_pixel(scene, kSize, kSize, kCentre, kCentre);
    REQUIRE(p);
    CHECK(p->x == kCentre);
    CHECK(p->row == kCentre);
    CHECK_FALSE(p->per_vertex);
    // By hand: the axis meets the egg at the equator's near side, z = r(0) = 45·w·(1 − w)·√(1 − 4w)
    // with w = 1/√32; its outward normal there is the implicit surface's gradient, pointing along +z.
    double w = 1.0 / std::sqrt(32.0);
    double r0 = 45.0 * w * (1.0 - w) * std::sqrt(1.0 - 4.0 * w);
    REQUIRE(p->exact);
    CHECK(p->exact->position.z == Approx(r0).epsilon(1e-13));
    CHECK(glm::distance(p->exact_normal, glm::normalize(egg_implicit_gradient(p->exact->position))) < 1e-12);
    CHECK(p->exact_normal.z > 0.9);
    // The mesh is within a small fraction of a unit of the surface (the auto tessellation's purpose),
    // and the default view is a translation only: eye = world − (0, 0, 20).
    CHECK(std::abs(p->world_position.x) < 1e-9);
    CHECK(std::abs(p->world_position.y) < 0.05);
    CHECK(p->world_position.z == Approx(r0).margin(0.01));
    CHECK(glm::distance(p->eye_position, p->world_position - glm::dvec3(0.0, 0.0, 20.0)) < 1e-12);
    CHECK(glm::dot(p->drawn_normal, p->exact_normal) > 0.99);
    CHECK(std::abs(glm::length(p->drawn_normal) - 1.0) < 1e-12);
    CHECK(p->light_world_positions.size() == scene.lights.size());
    // Per fragment the colour is the clamped sum of the base and each light's contribution.
    glm::dvec3 sum = p->terms.base;
    for (const LightTerms& light : p->terms.lights) sum += light.contribution;
    CHECK(glm::distance(p->terms.colour, glm::clamp(sum, 0.0, 1.0)) < 1e-15);
}

TEST_CASE("inspect_pixel per vertex: the corners' weights make up the point and the colour", "[inspect]") {
    const Scene scene = plain_scene(ShadingRate::vertex);
    std::optional<PixelInspection> p = inspect_pixel(scene, kSize, kSize, kCentre + 7, kCentre - 5);
    REQUIRE(p);
    CHECK(p->per_vertex);
    // Row 0 is the top: a pixel above and right of the centre sees a point above and right of the axis.
    CHECK(p->world_position.y > 0.0);
    CHECK(p->world_position.x > 0.0);
    double total = 0.0;
    glm::dvec3 point{0.0}, colour{0.0};
    for (const InspectedVertex& corner : p->vertices) {
        CHECK(corner.weight >= -1e-12);  // the pixel centre is inside the triangle drawn there
        CHECK(corner.weight <= 1.0 + 1e-12);
        total += corner.weight;
        point += corner.weight * corner.world_position;
        colour += corner.weight * corner.terms.colour;
    }
    CHECK(total == Approx(1.0).epsilon(1e-12));
    // Perspective-correct weights give the point on the flat triangle that the pixel centre sees.
    CHECK(glm::distance(point, p->world_position) < 1e-9);
    CHECK(glm::distance(colour, p->terms.colour) < 1e-12);  // Gouraud: the blended vertex colours
}
