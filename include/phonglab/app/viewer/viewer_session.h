// One viewer session, the desktop window's and the web page's alike: events in (the controller's
// handle_event, their console lines, the inspector following), the frame out (ViewerFrame with the
// inspector's reading and lines) and the effects (S, P, Esc or Q, I) done through a ViewerHost. A
// host says only how it waits for events, where a file goes (a file on disk, a download) and how it
// quits; it swaps the buffers after draw, so that what it adds (the desktop's panel) goes between.
// Free of GLFW and Dear ImGui, so that the web build compiles it.
#pragma once

#include <ctime>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/viewer_frame.h"
#include "phonglab/app/viewer/viewer_inspect.h"
#include "phonglab/core/image/image.h"
#include "phonglab/gl/renderer.h"
#include "phonglab/gl/text_overlay.h"

namespace phonglab::app {

// A console line, flushed (a pipe sees it at once).
void print_line(const std::string& line);

// What the window (or the canvas) shows: opaque, the background where nothing was drawn (the
// framebuffer's alpha is coverage, which render's output keeps for compare; the window ignores it).
Image as_the_window_shows(Image image);

// phonglab-YYYYMMDD-HHMMSS-NN.png for the second `when` and NN = n (01, 02, …): every name has the
// same length, so that sorting by name (bytes or a locale's collation alike) is sorting by time.
std::string screenshot_name(std::time_t when, int n);

// Why `scene` cannot be drawn where `offered` are the samples per pixel, as render says it
// ("NAME: /samples: 8: OFFERS 1, 4 samples per pixel"), or empty.
std::string scene_samples_refusal(const Scene& scene, const std::vector<int>& offered, const std::string& scene_name,
                                  const std::string& offers = "this GL context offers");

// The state a scene starts in, in a scene part of `size` (window coordinates); `file_text`: the
// scene file's, whose JSON pointers the panel marks (none for the default scene).
ViewerState start_state(const Scene& scene, const std::string& scene_name, glm::ivec2 size,
                        const std::vector<int>& offered, const std::optional<std::string>& file_text);

// What differs between the desktop and the page: where S and P put what they save, and what Esc
// and Q do. A save returns its console lines, or throws an exception saying why nothing was saved.
class ViewerHost {
public:
    virtual ~ViewerHost() = default;
    virtual std::string save_scene(const Scene& start, const Scene& now) = 0;
    virtual std::vector<std::string> save_screenshot(const Image& frame) = 0;
    virtual void quit() = 0;
};

class ViewerSession {
public:
    // Needs the current GL context, whose functions `loader` gives; `host` outlives this.
    ViewerSession(gl::GlLoader loader, ViewerHost& host, const Scene& scene, const std::string& scene_name,
                  glm::ivec2 size, const std::optional<std::string>& file_text);

    // The console's lines for the scene just started: the no-lights hint or the colour line, and
    // the near-plane warning for a framebuffer of `framebuffer` pixels.
    void say_scene(glm::ivec2 framebuffer) const;

    // Hands the events to the controller, prints their lines and keeps their effects for perform;
    // true when the picture may have changed. `host_takes` sees each event first (and may adjust
    // it): true where the host took it (the desktop's panel, the page's V), which the controller
    // then never sees.
    bool apply(const std::vector<Event>& events, const std::function<bool(Event&)>& host_takes = {});

    // The screenshots asked for since the last perform and not yet taken: the host draws for them.
    std::ptrdiff_t screenshots_due() const;

    // Draws the frame into the bound framebuffer's `size` pixels (ViewerFrame::draw, with the
    // inspector) and takes the screenshots due from it; the host swaps the buffers after. Returns
    // the frame's milliseconds.
    double draw(glm::ivec2 size, float pixels_per_point, bool settled);

    // Does what the events since the last perform asked: saves, quits, and for I selects the pixel
    // under the cursor (`window` and `framebuffer`: the sizes that turn it into pixels) and calls
    // `redraw` to read it. A screenshot that no draw took says that the window was minimised.
    void perform(glm::ivec2 window, glm::ivec2 framebuffer, const std::function<void()>& redraw);

    ViewerState& state() { return state_; }
    const ViewerState& state() const { return state_; }
    gl::Renderer& renderer() { return renderer_; }
    ViewerFrame& frame() { return frame_; }

private:
    gl::Renderer renderer_;
    gl::TextOverlay overlay_;
    ViewerHost& host_;
    ViewerState state_;
    ViewerFrame frame_{renderer_, overlay_};
    ViewerInspector inspector_;
    std::vector<Effect> effects_;       // since the last perform
    std::ptrdiff_t screenshots_taken_ = 0;  // of those asked for in effects_
};

}  // namespace phonglab::app
