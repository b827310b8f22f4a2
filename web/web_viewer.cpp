#include "web_viewer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <iostream>

#include <GLES3/gl3.h>
#include <emscripten.h>
#include <nlohmann/json.hpp>

#include "phonglab/core/render/sample_counts.h"
#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene_edit.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/app/viewer/viewer_inspect.h"

// EM_ASM's JavaScript names its arguments $0, $1, …
#pragma clang diagnostic ignored "-Wdollar-in-identifier-extension"

namespace phonglab::web {
namespace {

constexpr int kCanvasSize = 800;

void print_line(const std::string& line) {
    std::cout << line << std::endl;
}

// The page offers `bytes` as a download named `name` (page.js); the tests read what it offered.
void offer_download(const std::string& name, const std::string& bytes, const char* type) {
    EM_ASM({ phonglabOfferDownload(UTF8ToString($0), HEAPU8.slice($1, $1 + $2), UTF8ToString($3)); },
           name.c_str(), bytes.data(), bytes.size(), type);
}

// What the canvas shows: opaque, as the desktop's screenshots are (the framebuffer's alpha is coverage).
Image as_the_canvas_shows(Image image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

std::string screenshot_name(int n) {
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "phonglab-%Y%m%d-%H%M%S", std::localtime(&now));
    char name[64];
    std::snprintf(name, sizeof name, "%s-%02d.png", stamp, n);
    return name;
}

}  // namespace

WebViewer::WebViewer()
    : window_("phonglab", kCanvasSize, kCanvasSize),
      renderer_(app::GlfwWindow::loader()),
      overlay_(app::GlfwWindow::loader()),
      state_(app::initial_state(default_scene(), kCanvasSize, "the default scene")) {
    state_.offered_samples = renderer_.offered_sample_counts();
    state_.window_height = window_.window_size().y;
    print_line("phonglab in the browser: H shows the keys, V checks the frame against the CPU reference");
    print_line(app::colour_line(state_));
}

bool WebViewer::open_scene(const std::string& text, const std::string& name) {
    Scene scene;
    try {
        scene = parse_scene(text, name);
    } catch (const SceneError& error) {
        std::cerr << error.what() << " (the scene on screen is kept)" << std::endl;
        return false;
    }
    const std::vector<int>& offered = state_.offered_samples;
    if (!offers_samples(offered, scene.samples)) {
        std::cerr << name << ": /samples: " << scene.samples << ": this WebGL context offers "
                  << sample_counts_text(offered) << " (the scene on screen is kept)" << std::endl;
        return false;
    }
    app::ViewerState state = app::initial_state(scene, window_.window_size().x, name);
    state.offered_samples = offered;
    state.window_height = window_.window_size().y;
    state.help = state_.help;
    state.panel = state_.panel;
    state.file_pointers = scene_file_pointers(text);
    state_ = std::move(state);
    original_ = text;
    file_name_ = name;
    dirty_ = true;
    print_line("opened " + name);
    std::string hint = app::no_lights_hint(state_);
    std::replace(hint.begin(), hint.end(), '\n', ' ');
    print_line(state_.scene.lights.empty() ? hint : app::colour_line(state_));
    if (std::string why = near_plane_warning(state_.scene, kCanvasSize, kCanvasSize); !why.empty())
        print_line(why + " (scroll out to see it)");
    return true;
}

void WebViewer::step() {
    std::vector<app::Event> events = window_.wait_events(0.0);  // emscripten's GLFW never blocks
    events.insert(events.end(), scrolls_.begin(), scrolls_.end());
    scrolls_.clear();
    double now = emscripten_get_now();
    if (!events.empty()) {
        last_motion_ = now;
        settled_ = false;
    }
    // While a drag keeps N (drag_frame.h), a rest of kSettleSeconds draws the frame with N estimated.
    bool keeping = app::keeps_n(state_, renderer_.drawn_tessellation());
    if (keeping && !settled_ && now - last_motion_ >= app::kSettleSeconds * 1000.0) {
        settled_ = true;
        dirty_ = true;
    }
    bool screenshot = false;
    for (const app::Event& event : events) {
        // V is the page's (the desktop has `phonglab verify`): page.js checks and shows the heat map.
        const auto* key = std::get_if<app::KeyEvent>(&event);
        if (key && key->key == app::Key::other && key->name == "v") {
            if (!key->repeat) EM_ASM({ phonglabCheck(false); });
            continue;
        }
        const Scene before = state_.scene;
        const int light_before = state_.light;
        app::Update update = app::handle_event(std::move(state_), event);
        state_ = std::move(update.state);
        for (const std::string& line : update.lines) print_line(line);
        inspector_.follow(state_.scene != before || state_.light != light_before, state_.drag != app::Drag::none);
        dirty_ = dirty_ || !std::holds_alternative<app::CursorEvent>(event) || state_.drag != app::Drag::none;
        for (app::Effect effect : update.effects) {
            switch (effect) {
                case app::Effect::save_scene:
                    save_scene();
                    break;
                case app::Effect::save_screenshot:
                    screenshot = true;
                    break;
                case app::Effect::quit:
                    print_line("Esc and Q close the desktop viewer; a page closes with its tab");
                    break;
                case app::Effect::inspect_pixel:  // the cursor in framebuffer pixels, read in the next frame
                    inspector_.select(glm::ivec2(
                        glm::floor(state_.cursor * (glm::dvec2(window_.framebuffer_size()) /
                                                    glm::max(glm::dvec2(window_.window_size()), 1.0)))));
                    dirty_ = true;
                    break;
            }
        }
    }
    if (window_.needs_repaint()) dirty_ = true;
    if (dirty_ || screenshot) draw(screenshot);
    if (std::vector<app::PanelValue> now = app::panel_values(state_); now != panel_ || state_.panel != panel_shown_) {
        panel_ = std::move(now);
        panel_shown_ = state_.panel;
        ++panel_version_;
    }
}

std::string WebViewer::panel_json() const {
    static const char* const kControls[] = {"colour", "slider", "choice", "toggle", "tessellation"};
    nlohmann::json values = nlohmann::json::array();
    for (const app::PanelValue& v : panel_)
        values.push_back({{"id", v.id},
                          {"label", v.label},
                          {"group", v.group},
                          {"control", kControls[static_cast<int>(v.control)]},
                          {"value", {v.value.x, v.value.y, v.value.z}},
                          {"low", v.low},
                          {"high", v.high},
                          {"logarithmic", v.logarithmic},
                          {"whole", v.whole},
                          {"choices", v.choices},
                          {"filled_in", v.filled_in}});
    return nlohmann::json{{"shown", panel_shown_}, {"values", values}}.dump();
}

void WebViewer::set_panel_value(const std::string& id, double x, double y, double z) {
    scrolls_.push_back(app::PanelEvent{{x, y, z}, id});
}

void WebViewer::draw(bool screenshot) {
    glm::ivec2 size = window_.framebuffer_size();
    if (size.x <= 0 || size.y <= 0) return;
    float pixels_per_point = static_cast<float>(size.x) / std::max(1, window_.window_size().x);
    double ms = frame_.draw(
        state_, size, pixels_per_point, settled_,
        [&] { inspector_.after_scene(renderer_, state_.scene, state_.light, size, std::cout); },
        [&] { return app::view_lines(state_.scene, inspector_); });
    if (screenshot) {
        std::string name = screenshot_name(++screenshots_);
        offer_download(name, encode_png(as_the_canvas_shows(renderer_.read_pixels(size.x, size.y))),
                       "image/png");
        print_line("saved screenshot " + name + " (a download)");
    }
    window_.swap_buffers();
    window_.set_title(app::window_title(state_, ms));
    dirty_ = false;
}

// S: the scene file's own text with what changed since it was opened (scene_edit.h), as the desktop
// viewer writes it; the browser saves downloads without overwriting, so no numbered names here.
void WebViewer::save_scene() {
    try {
        offer_download(file_name_, edited_scene_json(original_, state_.start_scene, state_.scene),
                       "application/json");
        print_line("saved scene " + file_name_ + " (a download)");
    } catch (const std::exception& error) {
        print_line(std::string("cannot save the scene: ") + error.what());
    }
}

ReferenceCheck WebViewer::check_reference(Perturbation perturbation) {
    glm::ivec2 size = window_.framebuffer_size();
    print_line("checking the frame against the CPU reference (" + std::to_string(size.x) + "x" +
               std::to_string(size.y) + ") ...");
    ReferenceCheck check;
    try {
        check = check_against_reference(renderer_, state_.scene, size.x, size.y, perturbation);
    } catch (const std::exception& error) {
        check.report = std::string("cannot check: ") + error.what();
    }
    dirty_ = true;  // the canvas is drawn again with the viewer's markers and the help
    print_line(check.report);
    char timing[160];
    std::snprintf(timing, sizeof timing,
                  "reference check: %s (WebGL %.0f ms, CPU reference %.0f ms, match %.0f ms)",
                  check.matches ? "MATCH" : "NO MATCH", check.gpu_ms, check.reference_ms, check.match_ms);
    print_line(timing);
    return check;
}

double WebViewer::median_frame_ms(int frames) {
    glm::ivec2 size = window_.framebuffer_size();
    std::vector<double> times;
    // WebGL's glFinish returns before the GPU process has drawn: a one-pixel read waits for it.
    for (int i = 0; i < std::max(frames, 1); ++i) {
        double start = emscripten_get_now();
        frame_.draw(state_, size, 1.0f, settled_);
        std::uint8_t pixel[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        times.push_back(emscripten_get_now() - start);
    }
    std::sort(times.begin(), times.end());
    dirty_ = true;
    return times[times.size() / 2];
}

void WebViewer::scroll(double dy, double dx) {
    scrolls_.push_back(app::ScrollEvent{dy, dx});
}

std::string WebViewer::gl_renderer() const {
    const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name ? name : "";
}

}  // namespace phonglab::web
