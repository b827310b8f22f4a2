#include "phonglab/app/viewer/viewer_session.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <utility>

#include <glm/common.hpp>

#include "phonglab/core/render/sample_counts.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::app {

void print_line(const std::string& line) {
    std::cout << line << std::endl;
}

Image as_the_window_shows(Image image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

std::string screenshot_name(std::time_t when, int n) {
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "phonglab-%Y%m%d-%H%M%S", std::localtime(&when));
    char name[64];
    std::snprintf(name, sizeof name, "%s-%02d.png", stamp, n);
    return name;
}

std::string scene_samples_refusal(const Scene& scene, const std::vector<int>& offered, const std::string& scene_name,
                                  const std::string& offers) {
    return samples_refusal(scene.samples, offered, scene_name + ": /samples: " + std::to_string(scene.samples),
                           offers);
}

ViewerState start_state(const Scene& scene, const std::string& scene_name, glm::ivec2 size,
                        const std::vector<int>& offered, const std::optional<std::string>& file_text) {
    ViewerState state = initial_state(scene, size.x, scene_name);
    state.offered_samples = offered;
    state.window_height = size.y;
    if (file_text) state.file_pointers = scene_file_pointers(*file_text);
    return state;
}

ViewerSession::ViewerSession(gl::GlLoader loader, ViewerHost& host, const Scene& scene,
                             const std::string& scene_name, glm::ivec2 size,
                             const std::optional<std::string>& file_text)
    : renderer_(loader),
      overlay_(loader),
      host_(host),
      state_(start_state(scene, scene_name, size, renderer_.offered_sample_counts(), file_text)) {}

void ViewerSession::say_scene(glm::ivec2 framebuffer) const {
    std::string hint = no_lights_hint(state_);
    std::replace(hint.begin(), hint.end(), '\n', ' ');
    print_line(state_.scene.lights.empty() ? hint : colour_line(state_));
    if (std::string why = near_plane_warning(state_.scene, framebuffer.x, std::max(1, framebuffer.y)); !why.empty())
        print_line(why + " (scroll out to see it)");
}

bool ViewerSession::apply(const std::vector<Event>& events, const std::function<bool(Event&)>& host_takes) {
    bool changed = false;
    const Scene before = state_.scene;
    const int light_before = state_.light;
    for (Event event : events) {
        if (host_takes && host_takes(event)) continue;
        Update update = handle_event(std::move(state_), event);
        state_ = std::move(update.state);
        for (const std::string& line : update.lines) print_line(line);
        effects_.insert(effects_.end(), update.effects.begin(), update.effects.end());
        changed = changed || !std::holds_alternative<CursorEvent>(event) || state_.drag != Drag::none;
    }
    // Once a batch: a drag's change is read again where it ends (InspectedPixel::follow).
    inspector_.follow(state_.scene != before || state_.light != light_before, state_.drag != Drag::none);
    return changed;
}

std::ptrdiff_t ViewerSession::screenshots_due() const {
    return std::count(effects_.begin(), effects_.end(), Effect::save_screenshot) - screenshots_taken_;
}

double ViewerSession::draw(glm::ivec2 size, float pixels_per_point, bool settled) {
    double ms = frame_.draw(
        state_, size, pixels_per_point, settled,
        [&] { inspector_.after_scene(renderer_, state_.scene, state_.light, size, std::cout); },
        [&] { return view_lines(state_.scene, inspector_); });
    // From the back buffer, before the host swaps it (and before the desktop's panel goes over it).
    for (std::ptrdiff_t due = screenshots_due(); due > 0; --due, ++screenshots_taken_) {
        try {
            for (const std::string& line : host_.save_screenshot(
                     as_the_window_shows(renderer_.read_pixels(size.x, size.y))))
                print_line(line);
        } catch (const std::exception& error) {
            print_line(std::string("cannot save the screenshot: ") + error.what());
        }
    }
    return ms;
}

void ViewerSession::perform(glm::ivec2 window, glm::ivec2 framebuffer, const std::function<void()>& redraw) {
    // Moved out first: the redraw may apply events of its own (the desktop's panel).
    std::vector<Effect> effects = std::exchange(effects_, {});
    std::ptrdiff_t taken = std::exchange(screenshots_taken_, 0);
    for (Effect effect : effects) {
        switch (effect) {
            case Effect::save_scene:
                try {
                    print_line(host_.save_scene(state_.start_scene, state_.scene));
                } catch (const std::exception& error) {
                    print_line(std::string("cannot save the scene: ") + error.what());
                }
                break;
            case Effect::save_screenshot:  // taken by draw, unless there was no frame
                if (taken > 0)
                    --taken;
                else
                    print_line("cannot save a screenshot of a minimised window");
                break;
            case Effect::quit:
                host_.quit();
                break;
            case Effect::inspect_pixel: {  // the cursor in framebuffer pixels, drawn again to read it
                glm::dvec2 scale = glm::dvec2(framebuffer) / glm::max(glm::dvec2(window), glm::dvec2(1.0));
                inspector_.select(glm::ivec2(glm::floor(state_.cursor * scale)));
                redraw();
                break;
            }
        }
    }
}

}  // namespace phonglab::app
