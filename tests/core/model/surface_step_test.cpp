// The surface rate's Newton steps against the ray intersections of ray_hit.h: from a point just inside
// the object, as a mesh's point lies, the steps land on the ray's entry with the exact normal there.
#include "catch_compat.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "core/model/surface_step.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/ray_hit.h"

namespace phonglab {
namespace {

ObjectSettings egg(NormalMode normals = NormalMode::fixed) {
    ObjectSettings object;
    object.normals = normals;
    return object;
}

// A camera at `eye` looking at the origin (up along z where the eye is on the y axis).
glm::dmat4 view_from(glm::dvec3 eye) {
    Camera camera;
    camera.eye = eye;
    if (std::abs(eye.x) + std::abs(eye.z) < 1e-9) camera.up = {0.0, 0.0, 1.0};
    return view_matrix(camera);
}

// Steps from `inside` (world space) along the ray from the eye and the entry intersect_* finds there.
struct Landing {
    SurfacePoint point;
    std::optional<SurfaceHit> hit;
    glm::dvec3 world_position, world_normal;
};

Landing land(const ObjectSettings& object, glm::dvec3 eye, glm::dvec3 inside) {
    glm::dmat4 view = view_from(eye);
    glm::dvec3 mesh_point(view * glm::dvec4(inside, 1.0));
    Landing out{step_onto_surface(object, view, mesh_point, inside), std::nullopt, {}, {}};
    Ray ray{eye, inside - eye, 0.0, 1e300};
    out.hit = object.shape == Shape::egg ? intersect_egg(ray, object.normals) : intersect_sphere(ray, object.radius);
    glm::dmat4 world_of_eye = glm::inverse(view);
    out.world_position = glm::dvec3(world_of_eye * glm::dvec4(out.point.position, 1.0));
    out.world_normal = glm::dmat3(world_of_eye) * out.point.normal;
    return out;
}

}  // namespace

TEST_CASE("surface steps: from inside the egg onto the ray's entry, with the exact normal", "[surface]") {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int landed = 0, far_side = 0;
    for (int k = 0; k < 4000; ++k) {
        double u = unit(random), v = unit(random);
        glm::dvec3 surface = egg_point(u, v), normal = egg_normal_fixed(u, v);
        glm::dvec3 inside = surface - (0.001 + 0.05 * unit(random)) * normal;  // a chord's point
        double theta = 6.283185307179586 * unit(random), phi = 3.14159265 * (unit(random) - 0.5);
        glm::dvec3 eye = (12.0 + 30.0 * unit(random)) *
                         glm::dvec3(std::cos(phi) * std::cos(theta), std::sin(phi), std::cos(phi) * std::sin(theta));
        Landing l = land(egg(), eye, inside);
        REQUIRE(l.hit);  // a point inside the convex egg: the ray enters before it
        if (glm::dot(normal, eye - surface) <= 0.0) ++far_side;  // seen through the egg: the entry is elsewhere
        CAPTURE(u, v, eye.x, eye.y, eye.z, l.point.steps);
        CHECK(l.point.on_surface);
        CHECK(l.point.steps <= kMaxSurfaceSteps);
        CHECK(glm::length(l.world_position - l.hit->position) < 1e-6);
        CHECK(glm::length(l.world_normal - egg_normal_fixed(l.hit->u, l.hit->v)) < 1e-5);
        landed += glm::length(l.world_position - l.hit->position) < 1e-6;
    }
    CHECK(landed == 4000);
    CHECK(far_side > 500);  // the start past the deepest point, where the steps restart from the eye
}

TEST_CASE("surface steps: a point near the mesh lands in few steps", "[surface]") {
    // The default view and a point 0.01 inside, as an N ≈ 40 mesh's chord lies: quadratic convergence.
    Landing l = land(egg(), {0.0, 0.0, 10.0}, egg_point(0.7, 0.5) - 0.01 * egg_normal_fixed(0.7, 0.5));
    CHECK(l.point.steps <= 4);
    CHECK(glm::length(l.world_position - egg_point(0.7, 0.5)) < 0.02);
}

TEST_CASE("surface steps: raw egg normals keep the seed's sign, inward on the half z > 0", "[surface]") {
    glm::dvec3 eye{0.0, 0.0, 10.0};
    glm::dvec3 front = egg_point(0.7, 0.5) - 0.01 * egg_normal_fixed(0.7, 0.5);  // z > 0
    Landing fixed = land(egg(NormalMode::fixed), eye, front), raw = land(egg(NormalMode::raw), eye, front);
    CHECK(glm::length(raw.world_normal + fixed.world_normal) < 1e-12);
    CHECK(glm::length(raw.world_normal - raw.hit->normal) < 1e-5);  // intersect_egg's raw normal too
    glm::dvec3 back_eye{0.0, 0.0, -10.0};
    glm::dvec3 back = egg_point(0.3, 0.5) - 0.01 * egg_normal_fixed(0.3, 0.5);  // z < 0
    CHECK(glm::length(land(egg(NormalMode::raw), back_eye, back).world_normal -
                      land(egg(NormalMode::fixed), back_eye, back).world_normal) < 1e-12);
}

TEST_CASE("surface steps: at the egg's poles, seen along the axis", "[surface]") {
    for (double y : {-1.0, 1.0}) {
        glm::dvec3 eye{0.0, 20.0 * y, 0.0};
        Landing l = land(egg(), eye, {0.01, 4.9 * y, 0.02});
        REQUIRE(l.hit);
        CHECK(glm::length(l.world_position - l.hit->position) < 1e-6);
        CHECK(l.world_normal.y * y > 0.999);
    }
}

TEST_CASE("surface steps: the sphere", "[surface]") {
    ObjectSettings sphere;
    sphere.shape = Shape::sphere;
    sphere.radius = 2.5;
    for (glm::dvec3 eye : {glm::dvec3(0.0, 0.0, 9.0), glm::dvec3(4.0, -3.0, 5.0)}) {
        glm::dvec3 inside = 2.45 * glm::normalize(glm::dvec3(0.4, 0.3, 0.5));
        Landing l = land(sphere, eye, inside);
        REQUIRE(l.hit);
        CHECK(glm::length(l.world_position - l.hit->position) < 1e-6);
        CHECK(glm::length(l.world_normal - l.hit->normal) < 1e-6);
    }
}

TEST_CASE("surface steps: a point just outside whose ray misses says so", "[surface]") {
    // A millimetre beside the widest circle (r = 3.633229 at y = −1.153), seen from far along z, as
    // float may put a mesh point beside the outline: the ray passes by.
    Landing l = land(egg(), {0.0, -1.153, 3000.0}, {3.6343, -1.153, 0.0});
    CHECK_FALSE(l.hit);
    CHECK_FALSE(l.point.on_surface);
}

}  // namespace phonglab

namespace phonglab {

TEST_CASE("ray-cast steps: the ray's entry and its misses as intersect_egg finds them", "[surface]") {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    ObjectSettings object;
    int hits = 0, misses = 0;
    for (int k = 0; k < 4000; ++k) {
        double theta = 6.283185307179586 * unit(random), phi = 3.14159265 * (unit(random) - 0.5);
        glm::dvec3 eye = (5.5 + 40.0 * unit(random)) *
                         glm::dvec3(std::cos(phi) * std::cos(theta), std::sin(phi), std::cos(phi) * std::sin(theta));
        glm::dvec3 aim{8.0 * unit(random) - 4.0, 11.0 * unit(random) - 5.5, 8.0 * unit(random) - 4.0};
        Camera camera;
        camera.eye = eye;
        glm::dmat4 view = view_matrix(camera);
        glm::dvec3 aim_eye(view * glm::dvec4(aim, 1.0));
        SurfacePoint cast = cast_onto_surface(object, view, aim_eye, aim);
        std::optional<SurfaceHit> hit = intersect_egg({eye, aim - eye, 0.0, 1e300}, NormalMode::fixed);
        CAPTURE(k, eye.x, eye.y, eye.z, aim.x, aim.y, aim.z, cast.steps);
        CHECK(cast.steps <= kMaxRayCastSteps);
        if (!hit) {
            ++misses;
            CHECK_FALSE(cast.on_surface);
            continue;
        }
        ++hits;
        REQUIRE(cast.on_surface);
        glm::dvec3 world(glm::inverse(view) * glm::dvec4(cast.position, 1.0));
        CHECK(glm::length(world - hit->position) < 1e-6);
        CHECK(glm::length(glm::dmat3(glm::inverse(view)) * cast.normal - egg_normal_fixed(hit->u, hit->v)) < 1e-5);
    }
    CHECK(hits > 1000);
    CHECK(misses > 1000);
}

}  // namespace phonglab
