// Term views (render --term): each term alone on the GPU against the same view in the CPU reference,
// held to the image match of the full colour, for both lighting models and both shading rates; and
// each shown to fail on a wrong image.
#include "catch_compat.h"

#include <string>

#include "gpu_test_support.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab {
namespace {

constexpr LightingTerm kTerms[] = {LightingTerm::ambient, LightingTerm::diffuse, LightingTerm::specular,
                                   LightingTerm::attenuation, LightingTerm::n_dot_l};
constexpr int kSize = 256;

Scene term_scene(LightingTerm term, LightingModel model, ShadingRate rate) {
    Scene scene = default_scene();
    scene.object.tessellation = 64;
    scene.lighting.model.model = model;
    scene.lighting.shading = rate;
    return with_term_view(scene, term);
}

std::string name_of(LightingTerm term, LightingModel model, ShadingRate rate) {
    return "term-" + term_name(term) + (model == LightingModel::phong ? "-phong" : "-fixed-function") +
           (rate == ShadingRate::fragment ? "-fragment" : "-vertex");
}

}  // namespace

TEST_CASE("term views: the GPU matches the reference for each term", "[gpu][terms]") {
    for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function})
        for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
            for (LightingTerm term : kTerms) {
                Scene scene = term_scene(term, model, rate);
                Image gpu = test::headless().render(scene, kSize, kSize);
                test::MatchResult result =
                    test::check_against(name_of(term, model, rate), gpu, render_reference(scene, kSize, kSize));
                INFO(name_of(term, model, rate) << ": " << term_description(scene) << "\n" << result.report);
                CHECK(result.comparison.matches());
            }
}

TEST_CASE("term views: a term view is not the colour", "[gpu][terms]") {
    Scene colour = default_scene();
    colour.object.tessellation = 64;
    ReferenceRender reference = render_reference(colour, kSize, kSize);
    for (LightingTerm term : kTerms) {
        Scene scene = term_scene(term, LightingModel::phong, ShadingRate::fragment);
        INFO(term_name(term));
        CHECK_FALSE(test::check_against("term-not-colour-" + term_name(term),
                                        test::headless().render(scene, kSize, kSize), reference)
                        .comparison.matches());
    }
}

// Each term view's check must fail for a wrong image: the scale 5 % off, and (for the terms that
// depend on where the light is) a light moved 2 degrees.
TEST_CASE("term views: the image check fails for a wrong term image", "[gpu][terms]") {
    for (LightingTerm term : kTerms) {
        Scene scene = term_scene(term, LightingModel::phong, ShadingRate::fragment);
        ReferenceRender reference = render_reference(scene, kSize, kSize);
        Scene dimmer = scene;
        dimmer.lighting.model.term_scale *= 0.95;
        INFO(term_name(term));
        CHECK_FALSE(test::check_against("wrong-term-scale-" + term_name(term),
                                        test::headless().render(dimmer, kSize, kSize), reference)
                        .comparison.matches());
        if (term == LightingTerm::ambient) continue;  // the same wherever the light is
        Scene moved = scene;
        moved.lights[0].orbit.theta_deg += 2.0;
        CHECK_FALSE(test::check_against("wrong-term-light-moved-" + term_name(term),
                                        test::headless().render(moved, kSize, kSize), reference)
                        .comparison.matches());
    }
}

}  // namespace phonglab
