// The web page's entry points: main() opens the viewer and steps it once per animation frame; the
// functions below are what page.js calls (a scene from a file or a URL, the reference check, the frame
// times). Exceptions stop at this boundary: JavaScript gets a status, the console gets the reason.
#include <iostream>
#include <memory>

#include <emscripten.h>

#include "web_viewer.h"

namespace {

std::unique_ptr<phonglab::web::WebViewer>
    g_viewer;  // lives as long as the page: the main loop outlives main()
std::string g_heat_png, g_heat_legend, g_report, g_renderer, g_panel;

void step(void*) {
    try {
        g_viewer->step();
    } catch (const std::exception& error) {  // a GlError of a program the scene needs, a size past the limits
        std::cerr << "phonglab: " << error.what() << std::endl;
        emscripten_cancel_main_loop();
    }
}

}  // namespace

extern "C" {

// 1 where the scene was opened; 0 where it was refused (the console says why) or no viewer runs.
EMSCRIPTEN_KEEPALIVE int phonglab_open_scene(const char* text, const char* name) {
    return g_viewer && g_viewer->open_scene(text, name) ? 1 : 0;
}

// 1: the frame matches the reference; 0: it does not; -1: no viewer runs. wrong_image != 0 perturbs the
// GPU image first (reference_check.h), for the test that shows a wrong image fails. The report and the
// heat map stay readable until the next check.
EMSCRIPTEN_KEEPALIVE int phonglab_check_reference(int wrong_image) {
    if (!g_viewer) return -1;
    phonglab::web::ReferenceCheck check = g_viewer->check_reference(
        wrong_image ? phonglab::web::Perturbation::brighter_red : phonglab::web::Perturbation::none);
    g_heat_png = std::move(check.heat_png);
    g_heat_legend = std::move(check.heat_legend);
    g_report = std::move(check.report);
    return check.matches ? 1 : 0;
}
EMSCRIPTEN_KEEPALIVE const char* phonglab_check_report() {
    return g_report.c_str();
}
EMSCRIPTEN_KEEPALIVE const char* phonglab_heat_legend() {
    return g_heat_legend.c_str();
}
EMSCRIPTEN_KEEPALIVE const char* phonglab_heat_png() {
    return g_heat_png.data();
}
EMSCRIPTEN_KEEPALIVE int phonglab_heat_png_size() {
    return static_cast<int>(g_heat_png.size());
}

EMSCRIPTEN_KEEPALIVE double phonglab_median_frame_ms(int frames) {
    return g_viewer ? g_viewer->median_frame_ms(frames) : -1.0;
}

// A wheel turn: notches, positive away from the user (page.js).
EMSCRIPTEN_KEEPALIVE void phonglab_scroll(double dy, double dx) {
    if (g_viewer) g_viewer->scroll(dy, dx);
}

// The panel's values as JSON (web_viewer.h), its version (page.js redraws the controls when it
// changes), and a control's change.
EMSCRIPTEN_KEEPALIVE const char* phonglab_panel_json() {
    g_panel = g_viewer ? g_viewer->panel_json() : "{}";
    return g_panel.c_str();
}
EMSCRIPTEN_KEEPALIVE int phonglab_panel_version() {
    return g_viewer ? g_viewer->panel_version() : -1;
}
EMSCRIPTEN_KEEPALIVE void phonglab_panel_set(const char* id, double x, double y, double z) {
    if (g_viewer) g_viewer->set_panel_value(id, x, y, z);
}

EMSCRIPTEN_KEEPALIVE const char* phonglab_gl_renderer() {
    g_renderer = g_viewer ? g_viewer->gl_renderer() : "";
    return g_renderer.c_str();
}

}  // extern "C"

int main() {
    try {
        g_viewer = std::make_unique<phonglab::web::WebViewer>();
    } catch (const std::exception& error) {
        std::cerr << "phonglab: the page cannot run the viewer: " << error.what()
                  << " (it needs WebGL 2; phonglab render draws the scene to a PNG without a browser)"
                  << std::endl;
        EM_ASM({ phonglabStarted(0); });
        return 1;
    }
    EM_ASM({ phonglabStarted(1); });
    emscripten_set_main_loop_arg(step, nullptr, 0, false);
    return 0;
}
