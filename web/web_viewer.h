// The viewer in a web page: the desktop viewer's session (viewer_session.h) and input (glfw_window.h
// on emscripten's GLFW), stepped once per animation frame instead of waiting for events. P and S
// become downloads (page.js); a scene comes from the page (a file, ?scene=) as text; V checks the
// frame against the CPU reference in the page (reference_check.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "phonglab/app/viewer/glfw_window.h"
#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/panel_value.h"
#include "phonglab/app/viewer/viewer_session.h"
#include "reference_check.h"

namespace phonglab::web {

class WebViewer : public app::ViewerHost {
public:
    // Opens the canvas's WebGL 2 context and shows the default scene; throws app::WindowError or
    // gl::GlError.
    WebViewer();

    // The input since the last step, and a frame where it changed the picture.
    void step();

    // Replaces the scene with `text` (a scene file named `name`), as if the desktop viewer had been
    // started with it. A bad one is refused with the loader's error (its JSON pointer) on the console,
    // and the scene on screen stays as it was: returns false.
    bool open_scene(const std::string& text, const std::string& name);

    // The frame on screen (without the help and the viewer's marker outlines, which the reference does
    // not draw) matched against the CPU reference (reference_check.h); the verdict goes to the console.
    ReferenceCheck check_reference(Perturbation perturbation);

    // The median time of `frames` viewer frames (the scene and the text, up to a one-pixel read that
    // waits for them), in ms.
    double median_frame_ms(int frames);

    // A wheel turn in GLFW's terms: notches, positive away from the user (page.js converts the
    // browser's; emscripten's GLFW hands its scroll callback the browser's raw deltaY instead).
    void scroll(double dy, double dx);

    // The panel (panel_model.h) as the page's controls are made from it: {"shown", "values": [...]},
    // each value with the fields of PanelValue. `panel_version` changes whenever that text would.
    std::string panel_json() const;
    int panel_version() const { return panel_version_; }
    // A control changed: the value `id` to (x, y, z), applied in the next step as the desktop's
    // panel's change is, with the key's console line.
    void set_panel_value(const std::string& id, double x, double y, double z);

    std::string gl_renderer() const;  // what WebGL calls itself ("WebKit WebGL": the browser masks it)

    // The host's part (viewer_session.h): S and P offer downloads; Esc and Q only say what they do.
    std::string save_scene(const Scene& start, const Scene& now) override;
    std::vector<std::string> save_screenshot(const Image& frame) override;
    void quit() override;

private:
    void draw();

    app::GlfwWindow window_;
    app::ViewerSession session_;
    std::string original_;  // the scene file's text ("" for the default scene), which S edits
    std::string file_name_ = "phonglab-scene.json";
    double last_motion_ = 0.0;  // when the last event came, in ms since the page opened
    bool settled_ = false;      // the mouse has rested in this drag since the last motion
    bool dirty_ = true;         // the picture may have changed since it was last drawn
    int screenshots_ = 0;
    std::vector<app::Event> scrolls_;      // from page.js since the last step, the panel's changes too
    std::vector<app::PanelValue> panel_;   // what panel_json last listed
    bool panel_shown_ = true;
    int panel_version_ = 0;
};

}  // namespace phonglab::web
