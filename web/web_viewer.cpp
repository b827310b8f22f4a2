#include "web_viewer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <emscripten.h>
#include <nlohmann/json.hpp>

#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/app/viewer/panel_model.h"
#include "phonglab/core/scene/scene_edit.h"
#include "phonglab/core/scene/scene_json.h"

// EM_ASM's JavaScript names its arguments $0, $1, …
#pragma clang diagnostic ignored "-Wdollar-in-identifier-extension"

namespace phonglab::web {
namespace {

constexpr int kCanvasSize = 800;

// The page offers `bytes` as a download named `name` (page.js); the tests read what it offered.
void offer_download(const std::string& name, const std::string& bytes, const char* type) {
    EM_ASM({ phonglabOfferDownload(UTF8ToString($0), HEAPU8.slice($1, $1 + $2), UTF8ToString($3)); },
           name.c_str(), bytes.data(), bytes.size(), type);
}

}  // namespace

WebViewer::WebViewer()
    : window_("phonglab", kCanvasSize, kCanvasSize),
      session_(app::GlfwWindow::loader(), *this, default_scene(), "the default scene",
               {kCanvasSize, window_.window_size().y}, std::nullopt) {
    app::print_line("phonglab in the browser: H shows the keys, V checks the frame against the CPU reference");
    session_.say_scene({kCanvasSize, kCanvasSize});
}

bool WebViewer::open_scene(const std::string& text, const std::string& name) {
    Scene scene;
    try {
        scene = parse_scene(text, name);
    } catch (const SceneError& error) {
        std::cerr << error.what() << " (the scene on screen is kept)" << std::endl;
        return false;
    }
    app::ViewerState& state = session_.state();
    if (std::string refusal = app::scene_samples_refusal(scene, state.offered_samples, name, "this WebGL context offers");
        !refusal.empty()) {
        std::cerr << refusal << " (the scene on screen is kept)" << std::endl;
        return false;
    }
    app::ViewerState opened = app::start_state(scene, name, window_.window_size(), state.offered_samples, text);
    opened.help = state.help;
    opened.panel = state.panel;
    state = std::move(opened);
    original_ = text;
    file_name_ = name;
    dirty_ = true;
    app::print_line("opened " + name);
    session_.say_scene({kCanvasSize, kCanvasSize});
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
    bool keeping = app::keeps_n(session_.state(), session_.renderer().drawn_tessellation());
    if (keeping && !settled_ && now - last_motion_ >= app::kSettleSeconds * 1000.0) {
        settled_ = true;
        dirty_ = true;
    }
    // V is the page's (the desktop has `phonglab verify`): page.js checks and shows the heat map.
    bool changed = session_.apply(events, [](app::Event& event) {
        const auto* key = std::get_if<app::KeyEvent>(&event);
        if (!key || key->key != app::Key::other || key->name != "v") return false;
        if (!key->repeat) EM_ASM({ phonglabCheck(false); });
        return true;
    });
    if (changed || window_.needs_repaint()) dirty_ = true;
    bool drawn = dirty_ || session_.screenshots_due() > 0;
    if (drawn) draw();
    session_.perform(window_.window_size(), window_.framebuffer_size(), [&] { draw(); });
    // The panel's values can only have changed with a frame drawn: not listed again on the others
    // (an idle page steps sixty times a second), and "auto" shows the N the frame drew.
    if (!drawn && panel_version_ > 0) return;
    const app::ViewerState& state = session_.state();
    if (std::vector<app::PanelValue> now = app::panel_values(state, session_.renderer().drawn_tessellation());
        now != panel_ || state.panel != panel_shown_) {
        panel_ = std::move(now);
        panel_shown_ = state.panel;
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

void WebViewer::draw() {
    glm::ivec2 size = window_.framebuffer_size();
    if (size.x <= 0 || size.y <= 0) return;
    float pixels_per_point = static_cast<float>(size.x) / std::max(1, window_.window_size().x);
    double ms = session_.draw(size, pixels_per_point, settled_);
    window_.swap_buffers();
    window_.set_title(app::window_title(session_.state(), ms));
    dirty_ = false;
}

// S: the scene file's own text with what changed since it was opened (scene_edit.h), as the desktop
// viewer writes it; the browser saves downloads without overwriting, so no numbered names here.
std::string WebViewer::save_scene(const Scene& start, const Scene& now) {
    offer_download(file_name_, edited_scene_json(original_, start, now), "application/json");
    return "saved scene " + file_name_ + " (a download)";
}

std::vector<std::string> WebViewer::save_screenshot(const Image& frame) {
    std::string name = app::screenshot_name(std::time(nullptr), ++screenshots_);
    offer_download(name, encode_png(frame), "image/png");
    return {"saved screenshot " + name + " (a download)"};
}

void WebViewer::quit() {
    app::print_line("Esc and Q close the desktop viewer; a page closes with its tab");
}

ReferenceCheck WebViewer::check_reference(Perturbation perturbation) {
    glm::ivec2 size = window_.framebuffer_size();
    app::print_line("checking the frame against the CPU reference (" + std::to_string(size.x) + "x" +
               std::to_string(size.y) + ") ...");
    ReferenceCheck check;
    try {
        check = check_against_reference(session_.renderer(), session_.state().scene, size.x, size.y, perturbation);
    } catch (const std::exception& error) {
        check.report = std::string("cannot check: ") + error.what();
    }
    dirty_ = true;  // the canvas is drawn again with the viewer's markers and the help
    app::print_line(check.report);
    char timing[160];
    std::snprintf(timing, sizeof timing,
                  "reference check: %s (WebGL %.0f ms, CPU reference %.0f ms, match %.0f ms)",
                  check.matches ? "MATCH" : "NO MATCH", check.gpu_ms, check.reference_ms, check.match_ms);
    app::print_line(timing);
    return check;
}

double WebViewer::median_frame_ms(int frames) {
    glm::ivec2 size = window_.framebuffer_size();
    std::vector<double> times;
    // WebGL's glFinish returns before the GPU process has drawn: a one-pixel read waits for it.
    for (int i = 0; i < std::max(frames, 1); ++i) {
        double start = emscripten_get_now();
        session_.frame().draw(session_.state(), size, 1.0f, settled_);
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
