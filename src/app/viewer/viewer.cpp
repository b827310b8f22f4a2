#include "app/viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "phonglab/app/viewer/glfw_window.h"
#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/app/viewer/help_layout.h"
#include "phonglab/app/viewer/imgui_panel.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/app/viewer/scene_saving.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/scene/term_view.h"
#include "phonglab/gl/renderer.h"
#include "phonglab/gl/text_overlay.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/core/exit_status.h"
#include "phonglab/core/render/sample_counts.h"
#include "phonglab/core/scene/scene_input.h"
#include "phonglab/app/viewer/viewer_frame.h"
#include "phonglab/app/viewer/viewer_inspect.h"

namespace phonglab::app {
namespace {

constexpr int kWindowSize = 800;
// The narrowest scene beside the panel: a window narrower than the panel and this is all scene.
constexpr int kMinSceneWidth = 320;
const char* const kDefaultSceneFile = "phonglab-scene.json";
const char* const kHeadlessImage = "phonglab.png";

void print_line(const std::string& line) {
    std::cout << line << std::endl;
}  // endl: a pipe sees it at once

// phonglab-YYYYMMDD-HHMMSS-NN.png, NN = 01, 02, … within one second: every name has the same
// length, so that sorting by name (bytes or a locale's collation alike) is sorting by time.
std::filesystem::path screenshot_path() {
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "phonglab-%Y%m%d-%H%M%S", std::localtime(&now));
    std::filesystem::path path;
    for (int n = 1; path.empty() || std::filesystem::exists(path); ++n) {
        char name[64];
        std::snprintf(name, sizeof name, "%s-%02d.png", stamp, n);
        path = name;
    }
    return path;
}

// What the window shows: opaque, the background where nothing was drawn (the framebuffer's alpha is
// coverage, which render's output keeps for compare; the window ignores it).
Image as_the_window_shows(Image image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

// The message for a scene whose samples per pixel the context does not offer, as render says it, or empty.
std::string scene_samples_refusal(const Scene& scene, const std::vector<int>& offered,
                                  const std::string& scene_name) {
    return samples_refusal(scene.samples, offered,
                           scene_name + ": /samples: " + std::to_string(scene.samples),
                           "this GL context offers");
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

class Viewer {
public:
    // `original`: the scene file's text (empty for the default scene), which S edits.
    Viewer(GlfwWindow& window, const Scene& scene, std::string original, const ViewerOptions& options)
        : window_(window),
          renderer_(GlfwWindow::loader()),
          overlay_(GlfwWindow::loader()),
          state_(initial_state(scene, window.window_size().x - ImguiPanel::kWidth,
                               options.scene_file.value_or("the default scene"))),
          saver_(options.scene_file.value_or(kDefaultSceneFile), original) {
        state_.offered_samples = renderer_.offered_sample_counts();
        state_.window_height = window.window_size().y;
        window_width_ = window.window_size().x;
        try {
            panel_ = std::make_unique<ImguiPanel>(GlfwWindow::loader());
        } catch (const gl::GlError& error) {
            panel_problem_ = error.what();
            state_.panel = false;
            state_.window_width = window_width_;
            window_.set_size({window_width_ - ImguiPanel::kWidth, window.window_size().y});
        }
        if (options.scene_file) state_.file_pointers = scene_file_pointers(original);
    }

    // Why the scene cannot be drawn here (its samples per pixel), or empty.
    std::string refusal() const {
        return scene_samples_refusal(state_.scene, state_.offered_samples, state_.scene_name);
    }

    void run() {
        print_line("phonglab viewer: H shows the keys, Esc or Q quits");
        if (!panel_problem_.empty()) print_line("panel: none (" + panel_problem_ + "); every value keeps its key");
        std::string hint = no_lights_hint(state_);
        std::replace(hint.begin(), hint.end(), '\n', ' ');
        print_line(state_.scene.lights.empty() ? hint : colour_line(state_));
        glm::ivec2 size = window_.framebuffer_size();
        if (std::string why = near_plane_warning(state_.scene, size.x, std::max(1, size.y)); !why.empty())
            print_line(why + " (scroll out to see it)");
        while (!window_.should_close()) {
            // While a drag keeps N (drag_frame.h), a rest of kSettleSeconds draws the frame with N estimated.
            bool keeping = keeps_n(state_, renderer_.drawn_tessellation()) && !settled_;
            // Dear ImGui shows some answers to a click a frame later (a list opening): one more frame.
            bool panel_frame = std::exchange(panel_took_input_, false);
            std::vector<Event> events = window_.wait_events(panel_frame ? 0.0 : keeping ? kSettleSeconds : -1.0);
            if (!events.empty())
                settled_ = false;
            else if (keeping)
                settled_ = true;
            std::vector<Effect> effects;
            bool changed = apply(events, effects) || (keeping && settled_);
            auto screenshots = std::ranges::count(effects, Effect::save_screenshot);
            bool drawn = (window_.needs_repaint() || changed || screenshots > 0 || panel_frame) &&
                         draw_frame(screenshots, settled_);
            for (Effect effect : effects) perform(effect, drawn);
        }
    }

private:
    // Whether the panel is drawn: asked for (E), in a window with room for it beside a scene of
    // kMinSceneWidth; a narrower window is all scene.
    bool panel_shown() const {
        return panel_ && state_.panel && window_width_ >= ImguiPanel::kWidth + kMinSceneWidth;
    }
    // The panel's width in the cursor's coordinates: its strip at the window's right, or none.
    int panel_width() const { return panel_shown() ? ImguiPanel::kWidth : 0; }

    // Hands the events to the panel or the controller; true when the picture may have changed.
    bool apply(const std::vector<Event>& events, std::vector<Effect>& effects) {
        bool changed = false;
        const Scene before = state_.scene;
        const int light_before = state_.light;
        const bool panel_before = state_.panel;
        for (Event event : events) {
            if (panel_shown() && panel_->take(event, state_.window_width)) {
                changed = panel_took_input_ = true;
                continue;
            }
            if (auto* resize = std::get_if<ResizeEvent>(&event)) {
                window_width_ = resize->width;
                resize->width -= panel_width();  // the scene's part
            }
            if (panel_shown() && std::holds_alternative<CursorEvent>(event) && panel_->wants_frames()) changed = true;
            Update update = handle_event(std::move(state_), event);
            state_ = std::move(update.state);
            for (const std::string& line : update.lines) print_line(line);
            effects.insert(effects.end(), update.effects.begin(), update.effects.end());
            changed = changed || !std::holds_alternative<CursorEvent>(event) || state_.drag != Drag::none;
        }
        inspector_.follow(state_.scene != before || state_.light != light_before, state_.drag != Drag::none);
        if (!panel_ && state_.panel) {  // E with no panel to show
            state_.panel = false;
            print_line("panel: none (" + panel_problem_ + ")");
        }
        if (state_.panel != panel_before) {  // the window grows or shrinks by the strip: the scene keeps its size
            glm::ivec2 size = window_.window_size();
            int scene_width = state_.window_width;
            window_width_ = scene_width + (state_.panel ? ImguiPanel::kWidth : 0);
            if (!panel_shown()) window_width_ = scene_width;  // too narrow for it: nothing to make room for
            window_.set_size({window_width_, size.y});
        }
        return changed;
    }

    // Draws, takes the screenshots asked for (from the back buffer, before the swap) and shows the
    // frame; false when minimised, with nothing to draw into.
    bool draw_frame(std::ptrdiff_t screenshots, bool settled) {
        glm::ivec2 window_size = window_.window_size();
        glm::ivec2 framebuffer = window_.framebuffer_size();
        float pixels_per_point = static_cast<float>(framebuffer.x) / std::max(1, window_size.x);
        // The scene's part of the framebuffer: left of the panel's strip, where there is one.
        glm::ivec2 size{framebuffer.x - static_cast<int>(std::lround(panel_width() * pixels_per_point)), framebuffer.y};
        if (size.x <= 0 || size.y <= 0) return false;
        if (panel_shown()) {  // the panel first: a value changed there shows in this frame
            std::vector<Event> edits;
            for (const PanelValue& value : panel_->build(panel_values(state_, renderer_.drawn_tessellation()),
                                                        window_size, pixels_per_point))
                edits.push_back(PanelEvent{value.value, value.id});
            std::vector<Effect> none;
            apply(edits, none);
        }
        frame_ms_ = frame_.draw(state_, size, pixels_per_point, settled, [&] {
            inspector_.after_scene(renderer_, state_.scene, state_.light, size, std::cout);
        }, [&] { return view_lines(state_.scene, inspector_); });
        for (std::ptrdiff_t i = 0; i < screenshots; ++i) save_screenshot(size);
        if (panel_shown()) panel_->render();
        window_.swap_buffers();
        window_.set_title(window_title(state_, frame_ms_));
        return true;
    }

    void save_screenshot(glm::ivec2 size) {
        std::filesystem::path path = screenshot_path();
        try {
            save_png(path, as_the_window_shows(renderer_.read_pixels(size.x, size.y)));
            print_line("saved screenshot " + path.string());
            if (!told_opaque_)  // once a session: why compare refuses a screenshot against a render
                print_line(
                    "(screenshots are opaque, as the window shows them; phonglab compare reads coverage "
                    "from alpha, so compare images from phonglab render)");
            told_opaque_ = true;
        } catch (const std::exception& error) {
            print_line(std::string("cannot save the screenshot: ") + error.what());
        }
    }

    void perform(Effect effect, bool drawn) {
        switch (effect) {
            case Effect::save_scene:
                try {
                    print_line(saver_.save(state_.start_scene, state_.scene));
                } catch (const std::exception& error) {
                    print_line(std::string("cannot save the scene: ") + error.what());
                }
                break;
            case Effect::save_screenshot:  // taken by draw_frame, unless there was no frame
                if (!drawn) print_line("cannot save a screenshot of a minimised window");
                break;
            case Effect::quit:
                window_.close();
                break;
            case Effect::inspect_pixel: {  // the cursor in framebuffer pixels, drawn again to read it
                glm::dvec2 scale = glm::dvec2(window_.framebuffer_size()) /
                                   glm::max(glm::dvec2(window_.window_size()), glm::dvec2(1.0));
                inspector_.select(glm::ivec2(glm::floor(state_.cursor * scale)));
                draw_frame(0, false);
                break;
            }
        }
    }

    GlfwWindow& window_;
    gl::Renderer renderer_;
    gl::TextOverlay overlay_;
    std::unique_ptr<ImguiPanel> panel_;  // none where Dear ImGui's GL back end cannot reach this GL
    ViewerState state_;
    SceneSaver saver_;
    ViewerFrame frame_{renderer_, overlay_};
    double frame_ms_ = 0.0;
    bool settled_ = false;  // the mouse has rested in this drag since the last motion
    bool told_opaque_ = false;
    bool panel_took_input_ = false;  // since the last frame
    std::string panel_problem_;      // why there is no panel, where there is none
    int window_width_;               // in the cursor's coordinates, as the last resize said
    ViewerInspector inspector_;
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
