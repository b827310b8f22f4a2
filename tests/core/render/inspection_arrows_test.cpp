// The inspector's arrows point where the equation looks: their dot products are the inspection's
// N·L and R·V (or N·H), for both lighting models, and they are drawn as a shaft with a head.
#include <vector>

#include "catch_compat.h"
#include <glm/geometric.hpp>

#include "phonglab/core/render/inspection_arrows.h"

using namespace phonglab;

namespace {

// Every 4th pixel of a 120×120 frame of the default scene that sees the object, per fragment.
std::vector<PixelInspection> inspected(const Scene& scene) {
    std::vector<PixelInspection> found;
    for (int row = 2; row < 120; row += 4)
        for (int x = 2; x < 120; x += 4)
            if (auto in = inspect_pixel(scene, 120, 120, x, row)) found.push_back(*in);
    return found;
}

const Arrow& named(const std::vector<Arrow>& arrows, const std::string& name) {
    for (const Arrow& arrow : arrows)
        if (arrow.name == name) return arrow;
    FAIL("no arrow " << name);
    return arrows.front();
}

}  // namespace

TEST_CASE("the arrows' dot products are the inspection's N·L and R·V or N·H", "[inspect][arrows]") {
    for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function}) {
        Scene scene = default_scene();
        scene.lighting.model.model = model;
        std::vector<PixelInspection> points = inspected(scene);
        REQUIRE(points.size() > 40);
        int distinct_viewers = 0;
        for (const PixelInspection& in : points)
            for (int light = 0; light < static_cast<int>(scene.lights.size()); ++light) {
                std::vector<Arrow> arrows = inspection_arrows(scene, in, light);
                REQUIRE(arrows.size() == 4);
                const LightTerms& terms = in.terms.lights[static_cast<std::size_t>(light)];
                glm::dvec3 n = named(arrows, "N").direction, l = named(arrows, "L").direction,
                           v = named(arrows, "V").direction;
                INFO("pixel " << in.x << "," << in.row << " light " << light);
                for (glm::dvec3 d : {n, l, v}) CHECK(glm::length(d) == Approx(1.0).margin(1e-12));
                CHECK(glm::dot(n, l) == Approx(terms.n_dot_l).margin(1e-9));
                if (model == LightingModel::phong) {
                    glm::dvec3 r = named(arrows, "R").direction;
                    CHECK(glm::dot(r, v) == Approx(terms.specular_dot).margin(1e-9));
                    CHECK(glm::dot(v, glm::normalize(scene.camera.eye - in.world_position)) == Approx(1.0));
                } else {
                    CHECK(glm::dot(n, named(arrows, "H").direction) == Approx(terms.specular_dot).margin(1e-9));
                    // the infinite viewer is not the direction to the eye: a test that took one for the
                    // other would see the difference here
                    if (glm::dot(v, glm::normalize(scene.camera.eye - in.world_position)) < 0.9999) ++distinct_viewers;
                }
                for (const Arrow& arrow : arrows) CHECK(arrow.from == in.world_position);
            }
        if (model == LightingModel::fixed_function) CHECK(distinct_viewers > 20);
    }
}

TEST_CASE("a wrong reflection would be caught: R is not L mirrored in the view direction", "[inspect][arrows]") {
    Scene scene = default_scene();
    std::vector<PixelInspection> points = inspected(scene);
    int told_apart = 0;
    for (const PixelInspection& in : points) {
        std::vector<Arrow> arrows = inspection_arrows(scene, in, 0);
        glm::dvec3 v = named(arrows, "V").direction, l = named(arrows, "L").direction;
        glm::dvec3 wrong = 2.0 * glm::dot(v, l) * v - l;
        if (std::abs(glm::dot(wrong, v) - in.terms.lights[0].specular_dot) > 1e-3) ++told_apart;
    }
    CHECK(told_apart > static_cast<int>(points.size()) / 2);
}

TEST_CASE("an arrow is a shaft from the point and a head of four strokes at its tip", "[inspect][arrows]") {
    Arrow arrow{"N", "cyan", {0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}, glm::normalize(glm::dvec3(1.0, 1.0, 0.0))};
    std::vector<glm::vec3> lines = arrow_lines(arrow, 2.0);
    REQUIRE(lines.size() == 10);
    glm::dvec3 tip = arrow.from + 2.0 * arrow.direction;
    CHECK(glm::length(glm::dvec3(lines[0]) - arrow.from) < 1e-6);
    CHECK(glm::length(glm::dvec3(lines[1]) - tip) < 1e-6);
    for (std::size_t i = 2; i < lines.size(); i += 2) {
        CHECK(glm::length(glm::dvec3(lines[i]) - tip) < 1e-6);
        glm::dvec3 back = glm::dvec3(lines[i + 1]) - tip;
        CHECK(glm::dot(back, arrow.direction) == Approx(-0.5).margin(1e-6));  // a quarter of 2 back
        CHECK(glm::length(back - glm::dot(back, arrow.direction) * arrow.direction) == Approx(0.25).margin(1e-6));
    }
    CHECK(arrow_lines({"L", "orange", {1.0, 0.45, 0.0}, {0.0, 0.0, 0.0}, glm::dvec3(0.0)}, 1.0).empty());
    Scene scene = default_scene();
    CHECK(arrow_length(scene, scene.camera.eye - glm::dvec3(0.0, 0.0, 10.0)) == Approx(2.0));
}
