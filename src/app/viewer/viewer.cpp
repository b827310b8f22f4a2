#include "app/viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

#include "phonglab/app/viewer/glfw_window.h"
#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/app/viewer/help_layout.h"
#include "phonglab/app/viewer/imgui_panel.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/app/viewer/scene_saving.h"
#include "phonglab/gl/renderer.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/core/exit_status.h"
#include "phonglab/core/scene/scene_input.h"
#include "phonglab/app/viewer/viewer_session.h"

namespace phonglab::app {
namespace {

constexpr int kWindowSize = 800;
// The narrowest scene beside the panel: a window narrower than the panel and this is all scene.
constexpr int kMinSceneWidth = 320;
const char* const kDefaultSceneFile = "phonglab-scene.json";
const char* const kHeadlessImage = "phonglab.png";

// phonglab-YYYYMMDD-HHMMSS-NN.png, the first NN of this second that names no file.
std::filesystem::path screenshot_path() {
    std::time_t now = std::time(nullptr);
    std::filesystem::path path;
    for (int n = 1; path.empty() || std::filesystem::exists(path); ++n) path = screenshot_name(now, n);
    return path;
}

int render_headlessly(const Scene& scene, const std::string& scene_name, const std::string& why) {
    try {
        HeadlessRenderer renderer;
        if (std::string refusal = scene_samples_refusal(scene, renderer.offered_sample_counts(), scene_name);
            !refusal.empty()) {
            std::cerr << refusal << "\n";
            return kExitBadInput;
        }
        save_png(kHeadlessImage, as_the_window_shows(renderer.render(scene, kWindowSize, kWindowSize)));
    } catch (const std::exception& error) {
        std::cerr << "phonglab: no display (" << why
                  << "), and rendering without one failed too: " << error.what() << "\n";
        return kExitFailure;
    }
    print_line(std::string("no display (") + why + "): rendered the scene to " + kHeadlessImage +
               "; run phonglab on a desktop (or under xvfb-run) for the interactive viewer");
    return kExitOk;
}

// A display that is there but cannot run the viewer: one rule whether its OpenGL is missing or too
// old, exit status 1 and nothing written (render_headlessly is for a machine with no display at all).
int no_gl33(const std::string& what, const std::string& why) {
    std::string display = GlfwWindow::display_name();
    std::cerr << "phonglab: the display " << (display.empty() ? "GLFW opened" : display)
              << " is there, but it " << what << " (" << why
              << "): the viewer needs OpenGL 3.3 core; nothing was drawn. "
              << "phonglab render draws the scene to a PNG without a display.\n";
    return kExitFailure;
}

// The desktop's host of the session: GLFW's events, S to disk (SceneSaver), numbered screenshot
// files, Esc and Q closing the window, and the panel (ImguiPanel) in its strip beside the scene.
class Viewer : public ViewerHost {
public:
    // `original`: the scene file's text (empty for the default scene), which S edits.
    Viewer(GlfwWindow& window, const Scene& scene, std::string original, const ViewerOptions& options)
        : window_(window),
          session_(GlfwWindow::loader(), *this, scene, options.scene_file.value_or("the default scene"),
                   {window.window_size().x - ImguiPanel::kWidth, window.window_size().y},
                   options.scene_file ? std::optional<std::string>(original) : std::nullopt),
          saver_(options.scene_file.value_or(kDefaultSceneFile), original) {
        window_width_ = window.window_size().x;
        try {
            panel_ = std::make_unique<ImguiPanel>(GlfwWindow::loader());
        } catch (const gl::GlError& error) {
            panel_problem_ = error.what();
            state().panel = false;
            state().window_width = window_width_;
            window_.set_size({window_width_ - ImguiPanel::kWidth, window.window_size().y});
        }
    }

    // Why the scene cannot be drawn here (its samples per pixel), or empty.
    std::string refusal() const {
        const ViewerState& state = session_.state();
        return scene_samples_refusal(state.scene, state.offered_samples, state.scene_name);
    }

    void run() {
        print_line("phonglab viewer: H shows the keys, Esc or Q quits");
        if (!panel_problem_.empty()) print_line("panel: none (" + panel_problem_ + "); every value keeps its key");
        session_.say_scene(window_.framebuffer_size());
        while (!window_.should_close()) {
            // While a drag keeps N (drag_frame.h), a rest of kSettleSeconds draws the frame with N estimated.
            bool keeping = keeps_n(state(), session_.renderer().drawn_tessellation()) && !settled_;
            // Dear ImGui shows some answers to a click a frame later (a list opening): one more frame.
            bool panel_frame = std::exchange(panel_took_input_, false);
            std::vector<Event> events = window_.wait_events(panel_frame ? 0.0 : keeping ? kSettleSeconds : -1.0);
            if (!events.empty())
                settled_ = false;
            else if (keeping)
                settled_ = true;
            bool changed = apply(events) || (keeping && settled_);
            if (window_.needs_repaint() || changed || session_.screenshots_due() > 0 || panel_frame)
                draw_frame(settled_);
            session_.perform(window_.window_size(), window_.framebuffer_size(), [&] { draw_frame(false); });
        }
    }

    std::string save_scene(const Scene& start, const Scene& now) override { return saver_.save(start, now); }

    std::vector<std::string> save_screenshot(const Image& frame) override {
        std::filesystem::path path = screenshot_path();
        save_png(path, frame);
        std::vector<std::string> lines{"saved screenshot " + path.string()};
        if (!std::exchange(told_opaque_, true))  // once a session: why compare refuses a screenshot against a render
            lines.push_back(
                "(screenshots are opaque, as the window shows them; phonglab compare reads coverage "
                "from alpha, so compare images from phonglab render)");
        return lines;
    }

    void quit() override { window_.close(); }

private:
    ViewerState& state() { return session_.state(); }

    // Whether the panel is drawn: asked for (E), in a window with room for it beside a scene of
    // kMinSceneWidth; a narrower window is all scene.
    bool panel_shown() { return panel_ && state().panel && window_width_ >= ImguiPanel::kWidth + kMinSceneWidth; }
    // The panel's width in the cursor's coordinates: its strip at the window's right, or none.
    int panel_width() { return panel_shown() ? ImguiPanel::kWidth : 0; }

    // Hands the events to the panel or the session; true when the picture may have changed.
    bool apply(const std::vector<Event>& events) {
        bool panel_changed = false;
        const bool panel_before = state().panel;
        bool changed = session_.apply(events, [&](Event& event) {
            if (panel_shown() && panel_->take(event, state().window_width)) {
                panel_changed = panel_took_input_ = true;
                return true;
            }
            if (auto* resize = std::get_if<ResizeEvent>(&event)) {
                window_width_ = resize->width;
                resize->width -= panel_width();  // the scene's part
            }
            if (panel_shown() && std::holds_alternative<CursorEvent>(event) && panel_->wants_frames())
                panel_changed = true;
            return false;
        });
        if (!panel_ && state().panel) {  // E with no panel to show
            state().panel = false;
            print_line("panel: none (" + panel_problem_ + ")");
        }
        if (state().panel != panel_before) {  // the window grows or shrinks by the strip: the scene keeps its size
            glm::ivec2 size = window_.window_size();
            int scene_width = state().window_width;
            window_width_ = scene_width + (state().panel ? ImguiPanel::kWidth : 0);
            if (!panel_shown()) window_width_ = scene_width;  // too narrow for it: nothing to make room for
            window_.set_size({window_width_, size.y});
        }
        return changed || panel_changed;
    }

    // The panel built (its edits applied), the session's frame, the panel over its strip, and the
    // frame shown; nothing where the window is minimised, with nothing to draw into.
    void draw_frame(bool settled) {
        glm::ivec2 window_size = window_.window_size();
        glm::ivec2 framebuffer = window_.framebuffer_size();
        float pixels_per_point = static_cast<float>(framebuffer.x) / std::max(1, window_size.x);
        // The scene's part of the framebuffer: left of the panel's strip, where there is one.
        glm::ivec2 size{framebuffer.x - static_cast<int>(std::lround(panel_width() * pixels_per_point)), framebuffer.y};
        if (size.x <= 0 || size.y <= 0) return;
        if (panel_shown()) {  // the panel first: a value changed there shows in this frame
            std::vector<Event> edits;
            for (const PanelValue& value :
                 panel_->build(panel_values(state(), session_.renderer().drawn_tessellation()), window_size,
                               pixels_per_point))
                edits.push_back(PanelEvent{value.value, value.id});
            apply(edits);
        }
        double frame_ms = session_.draw(size, pixels_per_point, settled);
        if (panel_shown()) panel_->render();
        window_.swap_buffers();
        window_.set_title(window_title(state(), frame_ms));
    }

    GlfwWindow& window_;
    ViewerSession session_;
    std::unique_ptr<ImguiPanel> panel_;  // none where Dear ImGui's GL back end cannot reach this GL
    SceneSaver saver_;
    bool settled_ = false;  // the mouse has rested in this drag since the last motion
    bool told_opaque_ = false;
    bool panel_took_input_ = false;  // since the last frame
    std::string panel_problem_;      // why there is no panel, where there is none
    int window_width_;               // in the cursor's coordinates, as the last resize said
};

}  // namespace

int viewer_command(const ViewerOptions& options) {
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    const Scene& scene = input->scene;
    std::string original = std::move(input->text);
    try {
        GlfwWindow window("phonglab", kWindowSize + ImguiPanel::kWidth, kWindowSize);  // the panel on
        Viewer viewer(window, scene, std::move(original), options);
        if (std::string refusal = viewer.refusal(); !refusal.empty()) {
            std::cerr << refusal << "\n";
            return kExitBadInput;
        }
        viewer.run();
        return kExitOk;
    } catch (const WindowError& error) {
        if (error.kind == WindowError::Kind::no_display)
            return render_headlessly(scene, options.scene_file.value_or("the default scene"), error.what());
        return no_gl33(
            error.kind == WindowError::Kind::gl_missing ? "has no OpenGL" : "offers no OpenGL 3.3 core",
            error.what());
    } catch (const gl::GlError& error) {  // a window came, but its GL is older than 3.3 or fails the shaders
        return no_gl33("cannot run the viewer's OpenGL", error.what());
    }
}

}  // namespace phonglab::app
