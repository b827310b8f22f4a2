// The GPU image (EGL or OSMesa, llvmpipe) against the CPU reference, over a matrix of scenes,
// and proof that the check fails when the image is wrong.
#include "catch_compat.h"

#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

struct Variant {
    Shape shape = Shape::egg;
    LightingModel model = LightingModel::phong;
    ShadingRate rate = ShadingRate::fragment;
    NormalMode normals = NormalMode::fixed;
    bool overlays = false;
    int lights = 2;
    int width = 256, height = 256;
};

std::string name_of(const Variant& v) {
    return std::string(v.shape == Shape::egg ? "egg" : "sphere") + "-" +
           (v.model == LightingModel::phong ? "phong" : "fixed-function") + "-" +
           shading_rate_name(v.rate) + "-" +
           (v.shape == Shape::egg ? (v.normals == NormalMode::fixed ? "fixed-" : "raw-") : "") +
           (v.overlays ? "overlays-" : "plain-") + std::to_string(v.lights) + "lights-" + std::to_string(v.width) + "x" +
           std::to_string(v.height);
}

// Eight lights of different colours spread around the egg; together they exceed 1 and clamp.
std::vector<SceneLight> ring_of_lights(int count) {
    const glm::dvec3 palette[] = {{1, 0.2, 0.2}, {0.2, 1, 0.2}, {0.2, 0.2, 1}, {1, 1, 0.2},
                                  {1, 0.2, 1},   {0.2, 1, 1},   {1, 0.6, 0.2}, {0.6, 0.2, 1}};
    std::vector<SceneLight> lights;
    for (int i = 0; i < count; ++i) {
        SceneLight light = default_scene().lights[0];
        light.ambient = 0.05 * palette[i];
        light.diffuse = 0.6 * palette[i];
        light.orbit = {9.0 + i % 3, 20.0 + 45.0 * i, i % 2 ? 35.0 : -25.0};
        lights.push_back(light);
    }
    return lights;
}

Scene scene_of(const Variant& v) {
    Scene scene = default_scene();
    // A fixed N, so each variant draws the mesh it always drew ("auto" would pick one per size and
    // rate); the auto tessellation has its own GPU checks in auto_tessellation_gpu_test.cpp.
    scene.object.tessellation = 64;
    scene.object.shape = v.shape;
    scene.object.normals = v.normals;
    scene.lighting.model.model = v.model;
    scene.lighting.shading = v.rate;
    scene.overlays.normals = v.overlays;
    scene.overlays.light_markers = v.overlays;
    if (v.lights == 1) scene.lights.resize(1);
    if (v.lights == 8) scene.lights = ring_of_lights(8);
    return scene;
}

std::vector<Variant> matrix(Shape shape, LightingModel model) {
    std::vector<Variant> variants;
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex, ShadingRate::surface})
        for (NormalMode normals : {NormalMode::fixed, NormalMode::raw}) {
            if (shape == Shape::sphere && normals == NormalMode::raw) continue;  // the sphere has one kind
            for (bool overlays : {false, true})
                for (int lights : {1, 2, 8})
                    for (auto [w, h] : {std::pair{256, 256}, std::pair{301, 199}})
                        variants.push_back({shape, model, rate, normals, overlays, lights, w, h});
        }
    return variants;
}

void check_matrix(Shape shape, LightingModel model) {
    for (const Variant& v : matrix(shape, model)) {
        Scene scene = scene_of(v);
        Image gpu = test::headless().render(scene, v.width, v.height);
        ReferenceRender reference = test::context_reference(scene, v.width, v.height);
        test::MatchResult result = test::check_against(name_of(v), gpu, reference);
        INFO(name_of(v) << "\n" << result.report);
        CHECK(result.comparison.matches());
    }
}

}  // namespace

TEST_CASE("GPU matches the reference: egg with phong", "[gpu]") { check_matrix(Shape::egg, LightingModel::phong); }
TEST_CASE("GPU matches the reference: egg with fixed-function", "[gpu]") {
    check_matrix(Shape::egg, LightingModel::fixed_function);
}
TEST_CASE("GPU matches the reference: sphere with phong", "[gpu]") { check_matrix(Shape::sphere, LightingModel::phong); }
TEST_CASE("GPU matches the reference: sphere with fixed-function", "[gpu]") {
    check_matrix(Shape::sphere, LightingModel::fixed_function);
}

// The scene where ties decided a match (the three checks alone said "differ" at one pixel of 3902 in
// the interior): a normal line starting 0.001 px from a pixel centre, 1.6e-7 in front of the
// surface by the reference's doubles, behind it by llvmpipe's floats.
TEST_CASE("depth ties: a normal line's first pixel may be the line's or the surface's", "[gpu]") {
    Scene scene = default_scene();
    scene.object.tessellation = 56;
    scene.overlays.normals = true;
    ReferenceRender reference = test::context_reference(scene, 301, 199);
    Image gpu = test::headless().render(scene, 301, 199);
    Image resolved = resolve_ties(gpu, reference.image, reference.alternatives.front()).image;
    std::size_t decided_otherwise = 0;
    for (std::size_t i = 0; i < resolved.rgba.size(); i += 4)
        if (resolved.rgba[i] != reference.image.rgba[i] || resolved.rgba[i + 1] != reference.image.rgba[i + 1])
            ++decided_otherwise;
    CAPTURE(reference.depth_ties(), decided_otherwise);
    CHECK(reference.depth_ties() > 0);
    test::MatchResult result = test::check_against("depth-ties", gpu, reference);
    INFO(result.report);
    CHECK(result.comparison.matches());
}

// Each wrong image must be reported as different: otherwise the checks above prove nothing.
TEST_CASE("the image check fails for a wrong image", "[gpu]") {
    Scene scene = default_scene();
    const int w = 256, h = 256;
    ReferenceRender reference = test::context_reference(scene, w, h);

    SECTION("a light moved 2 degrees") {
        Scene moved = scene;
        moved.lights[0].orbit.theta_deg += 2.0;
        CHECK_FALSE(test::check_against("wrong-light-moved", test::headless().render(moved, w, h), reference)
                        .comparison.matches());
    }
    SECTION("shininess 20 -> 24") {
        Scene shinier = scene;
        shinier.material.shininess = 24.0;
        CHECK_FALSE(test::check_against("wrong-shininess", test::headless().render(shinier, w, h), reference)
                        .comparison.matches());
    }
    SECTION("one normal flipped") {
        Mesh mesh = build_object_mesh(resolved_object(scene, w, h));
        // The vertex that faces the camera most squarely: certainly visible and lit.
        std::size_t facing = 0;
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            if (mesh.vertices[i].normal.z > mesh.vertices[facing].normal.z) facing = i;
        mesh.vertices[facing].normal = -mesh.vertices[facing].normal;
        ReferenceRender flipped_reference = test::context_reference(scene, mesh, w, h);
        CHECK_FALSE(test::check_against("wrong-normal-flipped", test::headless().render(scene, w, h), flipped_reference)
                        .comparison.matches());
    }
}

}  // namespace phonglab
