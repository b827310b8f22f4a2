#include "app/cli/bench/viewer_frames_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/imgui_panel.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/app/cli/bench/timing.h"
#include "phonglab/app/viewer/viewer_frame.h"

namespace phonglab::bench {
namespace {

using namespace phonglab::app;  // the viewer's state and events, as the window applies them

constexpr int kSize = 800;

// A student's action, one step a frame: the state before the frame, changed by the action's events.
struct Action {
    const char* name;
    ViewerState state;
    std::function<void(ViewerState&, int frame)> step;  // the events of one frame
    bool estimate_every_frame = false;                  // the earlier viewer: N estimated in drags too
    bool panel = false;  // with the panel beside the scene (imgui_panel.h), laid out and drawn each frame
};

void apply(ViewerState& s, const Event& event) {
    s = handle_event(std::move(s), event).state;
}

void nothing(ViewerState&, int) {}

void colour_step(ViewerState& s, int frame) {
    apply(s, KeyEvent{frame % 2 == 0 ? Key::up : Key::down});
}

// A circle of 60 px about the window's middle (the camera), or of 40 px about the marker (the light).
glm::dvec2 on_circle(glm::dvec2 centre, double radius, int frame) {
    double t = 0.05 * frame;
    return centre + radius * glm::dvec2(std::cos(t), std::sin(t));
}

std::vector<Action> with_panel(std::vector<Action> shown) {
    for (Action& action : shown) action.panel = true;
    return shown;
}

ViewerState dragging(ViewerState s, MouseButton button, glm::dvec2 at) {
    apply(s, ButtonEvent{button, true, at});
    return s;
}

std::vector<Action> actions(const Scene& scene) {
    ViewerState still = initial_state(scene, kSize);
    ViewerState help = still;
    help.help = true;
    glm::dvec2 middle(kSize / 2.0),
        marker = light_on_window({scene.camera, {kSize, kSize}}, scene.lights.at(0).orbit).value_or(middle);
    auto camera = [middle](ViewerState& s, int f) { apply(s, CursorEvent{on_circle(middle, 60.0, f)}); };
    auto light = [marker](ViewerState& s, int f) { apply(s, CursorEvent{on_circle(marker, 40.0, f)}); };
    auto camera_drag = [&](ViewerState s) {
        return dragging(s, MouseButton::right, on_circle(middle, 60.0, 0));
    };
    auto light_drag = [&](ViewerState s) {
        return dragging(s, MouseButton::left, on_circle(marker, 40.0, 0));
    };
    std::vector<Action> list{
        {"still, help off", still, nothing},
        {"colour step, help off", still, colour_step},
        {"camera drag, help off", camera_drag(still), camera},
        {"light drag, help off", light_drag(still), light},
        {"still, help on", help, nothing},
        {"colour step, help on", help, colour_step},
        {"camera drag, help on", camera_drag(help), camera},
        {"light drag, help on", light_drag(help), light},
        {"earlier: camera drag, N estimated every frame", camera_drag(still), camera, true},
        {"earlier: light drag, N estimated every frame", light_drag(still), light, true},
    };
    for (Action& action : with_panel({{"still, panel shown", still, nothing},
                                      {"colour step, panel shown", still, colour_step},
                                      {"light drag, panel shown", light_drag(still), light}}))
        list.push_back(std::move(action));
    return list;
}

// One frame as the window draws it with the panel: the panel laid out first (its changes, none
// here, would apply before the scene), the scene and its text, then the panel over its strip.
double panel_frame(ViewerFrame& frame, ImguiPanel& panel, gl::Renderer& renderer, const Action& action) {
    auto start = std::chrono::steady_clock::now();
    panel.build(panel_values(action.state, renderer.drawn_tessellation()), {kSize + ImguiPanel::kWidth, kSize}, 1.0f);
    frame.draw(action.state, {kSize, kSize}, 1.0f, action.estimate_every_frame);
    panel.render();
    renderer.finish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string report_viewer_frames(HeadlessRenderer& gpu, const Scene& scene, int frames) {
    if (scene.lights.empty()) return "\nviewer-like frames: the scene has no lights to drag; not measured\n";
    gpu.make_current(kSize + ImguiPanel::kWidth, kSize);  // room for the panel's strip
    gl::TextOverlay overlay;
    ViewerFrame frame(gpu.renderer(), overlay);
    std::unique_ptr<ImguiPanel> panel;
    std::string no_panel;
    try {
        panel = std::make_unique<ImguiPanel>(gpu.loader());
    } catch (const gl::GlError& error) {
        no_panel = std::string("  (no panel rows: ") + error.what() + ")\n";
    }
    std::vector<Action> list = actions(scene);
    if (!panel) std::erase_if(list, [](const Action& action) { return action.panel; });
    // Each turn's first frame is untimed: it may rebuild what another action left (medians_in_turns).
    const int turns = std::max(1, frames / (kTurnFrames - 1));
    std::vector<std::function<double()>> action_frames;
    for (Action& action : list)
        action_frames.push_back([&action, &frame, &panel, &gpu, step = 1]() mutable {
            action.step(action.state, step++);
            if (action.panel) return panel_frame(frame, *panel, gpu.renderer(), action);
            return frame.draw(action.state, {kSize, kSize}, 1.0f, action.estimate_every_frame);
        });
    std::vector<double> medians = medians_in_turns(turns, action_frames);
    std::string text =
        "\nviewer-like frames at 800x800: the viewer's frame (scene, help, glFinish; with the panel, its " +
        std::to_string(ImguiPanel::kWidth) + " px strip laid out and drawn too); medians of " +
        std::to_string(turns * (kTurnFrames - 1)) + " frames, ratio to a still frame\n";
    for (std::size_t a = 0; a < list.size(); ++a) {
        char line[200];
        std::snprintf(line, sizeof line, "  %-52s %7.2f ms  %5.2f\n", list[a].name, medians[a],
                      medians[a] / medians[0]);
        text += line;
    }
    return text + no_panel;
}

}  // namespace phonglab::bench
