// The term views' scale bar, GL-free: labelled with the grey's mapping (term_view.h), in a corner clear
// of the scene and the help, and only in the views of a factor.
#include "catch_compat.h"

#include "phonglab/app/viewer/term_scale_bar.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

glm::vec2 monospaced(const std::string& text) {  // stb_easy_font's proportions, as help_layout_test's
    float widest = 0.0f, width = 0.0f, lines = 1.0f;
    for (char c : text) {
        width = c == '\n' ? 0.0f : width + 6.0f;
        lines += c == '\n' ? 1.0f : 0.0f;
        widest = std::max(widest, width);
    }
    return {widest, 12.0f * lines};
}

std::optional<ScaleBar> bar_of(const Scene& scene, const std::vector<TextBlock>& taken = {}) {
    return term_scale_bar(scene, {800, 800}, 1.0f, monospaced, scene_on_screen(scene, {800, 800}), taken);
}

std::vector<std::string> texts(const ScaleBar& bar) {
    std::vector<std::string> all;
    for (const TextBlock& label : bar.labels) all.push_back(label.text);
    return all;
}

}  // namespace

TEST_CASE("the scale bar says what grey means in the attenuation and N.L views", "[help]") {
    Scene scene = with_term_view(default_scene(), LightingTerm::attenuation);  // two lights, x 0.5
    std::optional<ScaleBar> bar = bar_of(scene);
    REQUIRE(bar);
    CHECK(texts(*bar) == std::vector<std::string>{"grey: the 2 lights' mean of 1/(a + b*d + c*d^2)", "0", "0.5", "1"});
    CHECK(bar->column_width * kScaleBarLevels == 256);
    scene = with_term_view(default_scene(), LightingTerm::n_dot_l);
    scene.lighting.model.term_scale = 0.25;  // grey 1 is a sum of 4: a mean of 2
    bar = bar_of(scene);
    REQUIRE(bar);
    CHECK(texts(*bar) == std::vector<std::string>{"grey: the 2 lights' mean of max(N.L, 0)", "0", "1", "2"});
    // The values under the ramp's ends are the ends' greys, by the mapping itself.
    std::optional<TermGreyScale> grey = term_grey_scale(scene);
    REQUIRE(grey);
    CHECK(grey->high * scene.lighting.model.term_scale * 2.0 == Approx(1.0));
    CHECK(grey->low == 0.0);
}

TEST_CASE("the scale bar keeps clear of the scene and the help, and is there in no other view", "[help]") {
    Scene scene = with_term_view(default_scene(), LightingTerm::attenuation);
    SceneMask mask = scene_on_screen(scene, {800, 800});
    std::optional<ScaleBar> free = bar_of(scene);
    REQUIRE(free);
    glm::vec2 low = glm::vec2(free->ramp_origin) - 1.0f;
    glm::vec2 high = low + glm::vec2(free->column_width * kScaleBarLevels + 2, free->height + 2);
    CHECK(mask.clear(low, high));
    // The help's text where the bar went: it goes to another corner.
    TextBlock help{"status\nlines", low - 10.0f, 2.0f, Corner::bottom_left};
    std::optional<ScaleBar> moved = bar_of(scene, {help});
    REQUIRE(moved);
    CHECK(moved->ramp_origin != free->ramp_origin);
    for (LightingTerm term : {LightingTerm::colour, LightingTerm::ambient, LightingTerm::diffuse,
                              LightingTerm::specular})
        CHECK_FALSE(bar_of(with_term_view(default_scene(), term)));
}

}  // namespace phonglab::app
