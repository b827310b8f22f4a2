// The desktop's panel (panel_model.h) drawn with Dear ImGui, as Debian's libimgui-dev builds it
// (its core and its OpenGL 3 back end), in a strip of its own at the window's right: the scene
// keeps its pixels whether the panel is shown or not. It is fed the viewer's own pointer events
// rather than GLFW's, so that the window and the bench's headless frames run the same code, and it
// takes no text: its sliders and colour fields are dragged, never typed into.
#pragma once

#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/panel_value.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::app {

class ImguiPanel {
public:
    static constexpr int kWidth = 360;  // the strip's width, in window coordinates

    // Needs the current GL 3.3 context, whose functions `loader` gives, and is its only Dear ImGui context.
    explicit ImguiPanel(gl::GlLoader loader);
    ~ImguiPanel();
    ImguiPanel(const ImguiPanel&) = delete;
    ImguiPanel& operator=(const ImguiPanel&) = delete;

    // Whether the panel takes the event rather than the controller: a press or the wheel over the
    // strip (x ≥ scene_width), and every pointer event while a press that began there lasts. It
    // sees every cursor move, taken or not.
    bool take(const Event& event, int scene_width);
    // The cursor is over the strip or an item is held: a cursor move changes what it draws.
    bool wants_frames() const;

    // Lays the values out in the strip of a window `window_size` in window coordinates, with
    // `pixels_per_point` framebuffer pixels to each; returns the values changed in this frame, with
    // their new values (colours snapped to the lab's 0.1 grid while its box is ticked).
    std::vector<PanelValue> build(const std::vector<PanelValue>& values, glm::ivec2 window_size,
                                  float pixels_per_point);
    // Draws what build laid out over the bound framebuffer.
    void render();

    struct Input;

private:
    std::unique_ptr<Input> input_;
};

}  // namespace phonglab::app
