// The desktop's panel (imgui_panel.h) in a headless context beside the viewer's own frame: the
// scene's pixels are the same with the panel drawn beside them, the strip is the panel's, and a
// click in it reaches the value under it. Dear ImGui's GL back end reaches GL through libGL, so in
// an OSMesa context there is no panel, and it says so.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/app/viewer/imgui_panel.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/app/viewer/viewer_frame.h"

namespace phonglab {
namespace {

constexpr int kScene = 800;
constexpr int kWindow = kScene + app::ImguiPanel::kWidth;

// The panel, or none where the context is OSMesa (checked to be the reason).
std::unique_ptr<app::ImguiPanel> panel_or_none(HeadlessRenderer& gpu) {
    try {
        return std::make_unique<app::ImguiPanel>(gpu.loader());
    } catch (const gl::GlError& error) {
        REQUIRE(context_from_environment() == HeadlessContext::osmesa);
        CHECK(std::string(error.what()).find("OSMesa") != std::string::npos);
        return nullptr;
    }
}

// The frame as the window draws it: the panel laid out, the scene, the panel over its strip.
Image window_frame(HeadlessRenderer& gpu, app::ViewerFrame& frame, app::ImguiPanel* panel,
                   const app::ViewerState& state, std::vector<app::PanelValue>* changed = nullptr) {
    std::vector<app::PanelValue> edits;
    if (panel) edits = panel->build(app::panel_values(state), {kWindow, kScene}, 1.0f);
    frame.draw(state, {kScene, kScene}, 1.0f);
    if (panel) panel->render();
    if (changed) *changed = edits;
    return gpu.renderer().read_pixels(kWindow, kScene);
}

// Pixels of the rectangle [x0, x1) × [0, kScene) where the two images differ.
int differing(const Image& a, const Image& b, int x0, int x1) {
    int count = 0;
    for (int y = 0; y < kScene; ++y)
        for (int x = x0; x < x1; ++x)
            count += !std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
    return count;
}

}  // namespace

TEST_CASE("the panel: the scene's pixels the same beside it, its strip its own, a click reaches the tick box under it",
          "[gpu][panel]") {
    HeadlessRenderer& gpu = test::headless();
    gpu.make_current(kWindow, kScene);
    gl::TextOverlay overlay;
    app::ViewerFrame frame(gpu.renderer(), overlay);
    app::ViewerState state = app::initial_state(default_scene(), kScene);
    state.window_height = kScene;
    std::unique_ptr<app::ImguiPanel> panel = panel_or_none(gpu);
    if (!panel) return;

    Image alone = window_frame(gpu, frame, nullptr, state);
    Image beside = window_frame(gpu, frame, panel.get(), state);
    CHECK(differing(alone, beside, 0, kScene) == 0);
    int strip = differing(alone, beside, kScene, kWindow);
    CHECK(strip > kScene * app::ImguiPanel::kWidth / 2);  // the panel's background and widgets, not the scene's

    // "ray-cast, no mesh (X)": its tick box, where the layout puts it for the default scene.
    const glm::dvec2 tick(kScene + 15, 574);
    std::vector<app::PanelValue> changed;
    CHECK_FALSE(panel->take(app::ButtonEvent{app::MouseButton::left, true, {200, 574}}, kScene));  // the scene's
    CHECK_FALSE(panel->take(app::ButtonEvent{app::MouseButton::left, false, {200, 574}}, kScene));
    CHECK_FALSE(panel->take(app::CursorEvent{tick}, kScene));  // seen, and still the scene's
    window_frame(gpu, frame, panel.get(), state, &changed);
    CHECK(panel->take(app::ButtonEvent{app::MouseButton::left, true, tick}, kScene));
    CHECK(panel->take(app::ButtonEvent{app::MouseButton::left, false, tick}, kScene));
    // The press and the release within one frame: Dear ImGui 1.86 sees the press in this frame and
    // the release, which ticks the box, in the next (as the viewer draws one more frame after input).
    window_frame(gpu, frame, panel.get(), state, &changed);
    if (changed.empty()) window_frame(gpu, frame, panel.get(), state, &changed);
    REQUIRE(changed.size() == 1);
    CHECK(changed[0].id == "viewer/ray_cast");
    CHECK(changed[0].value.x == 1.0);

    // Drawn again unchanged, the strip is the same: kept, not drawn anew differently.
    panel->take(app::CursorEvent{{200, 574}}, kScene);  // the mouse back over the scene: nothing hovered
    Image again = window_frame(gpu, frame, panel.get(), state);
    Image twice = window_frame(gpu, frame, panel.get(), state);
    CHECK(differing(again, twice, 0, kWindow) == 0);

    // Values changed (a colour, an angle, a value's text one glyph longer): the rows drawn again
    // make the strip that a panel drawing everything anew makes.
    app::ViewerState changed_state = state;
    changed_state.scene.lights[0].diffuse.g = 0.3;
    changed_state.scene.lights[0].orbit.theta_deg = 61.25;
    changed_state.scene.material.shininess = 128;
    Image in_part = window_frame(gpu, frame, panel.get(), changed_state);
    CHECK(differing(again, in_part, kScene, kWindow) > 0);
    panel.reset();
    panel = std::make_unique<app::ImguiPanel>(gpu.loader());
    window_frame(gpu, frame, panel.get(), changed_state);
    Image anew = window_frame(gpu, frame, panel.get(), changed_state);
    CHECK(differing(in_part, anew, kScene, kWindow) == 0);
}

}  // namespace phonglab
