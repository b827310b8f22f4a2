// The viewer's only contact with GLFW: a window with an OpenGL 3.3 core context, and its input
// translated into controller events.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/gl/renderer.h"

struct GLFWwindow;

namespace phonglab::app {

// Why no window could be opened: no display at all (GLFW cannot start), or a display that is there
// but whose OpenGL is missing (no GLX on the X server) or older than 3.3 core.
class WindowError : public std::runtime_error {
public:
    enum class Kind { no_display, gl_missing, gl_too_old };
    WindowError(Kind kind, const std::string& message) : std::runtime_error(message), kind(kind) {}
    Kind kind;
};

class GlfwWindow {
public:
    // Initialises GLFW and opens a window whose 3.3 core context is made current; throws WindowError.
    GlfwWindow(const char* title, int width, int height);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    static gl::GlLoader loader();  // glfwGetProcAddress, for the renderer

    // The display GLFW connects to, for messages: $DISPLAY or $WAYLAND_DISPLAY ("" when neither is set).
    static std::string display_name();

    // Sleeps until input arrives (or the window needs repainting), or at most timeout_seconds where that
    // is ≥ 0, and returns the input since the last call (none after a timeout).
    std::vector<Event> wait_events(double timeout_seconds = -1.0);
    bool needs_repaint();  // exposed or resized since the last call

    bool should_close() const;
    void close();
    glm::ivec2 framebuffer_size() const;
    glm::ivec2 window_size() const;  // in the cursor's coordinates
    void set_title(const std::string& title);
    void set_size(glm::ivec2 size);  // in the cursor's coordinates; the window system may refuse it
    void swap_buffers();

    struct Input;  // what the callbacks collect; public so that they can reach it

private:
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<Input> input_;
};

}  // namespace phonglab::app
