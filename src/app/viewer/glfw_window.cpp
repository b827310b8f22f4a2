#include "phonglab/app/viewer/glfw_window.h"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#define GLFW_INCLUDE_NONE  // glad, inside the renderer, brings GL; GLFW must not
#include <GLFW/glfw3.h>

namespace phonglab::app {

struct GlfwWindow::Input {
    std::vector<Event> events;
    bool repaint = true;
};

namespace {

// GLFW reports errors through a callback; the last one explains a failed init or window.
int g_last_error = GLFW_NO_ERROR;
std::string g_last_description;

void on_error(int code, const char* description) {
    g_last_error = code;
    g_last_description = description ? description : "unknown error";
}

// Whether a Wayland compositor can be reached as libwayland-client looks for one: the socket handed
// over in WAYLAND_SOCKET, else WAYLAND_DISPLAY (default wayland-0), absolute or in XDG_RUNTIME_DIR.
[[maybe_unused]] bool wayland_display_reachable() {  // unused where the system has its own windows
    if (const char* socket = std::getenv("WAYLAND_SOCKET"); socket && *socket) return true;
    const char* display = std::getenv("WAYLAND_DISPLAY");
    std::string name = display && *display ? display : "wayland-0";
    std::error_code unreadable;  // a folder that cannot be looked into holds no reachable socket
    if (name.front() == '/') return std::filesystem::exists(name, unreadable);
    const char* runtime = std::getenv("XDG_RUNTIME_DIR");
    return runtime && *runtime && std::filesystem::exists(std::filesystem::path(runtime) / name, unreadable);
}

// Whether any display is named or reachable. Where none is, GLFW is not started at all: GLFW 3.4
// would load libX11, fail to connect and unload it again, and what libX11 had allocated would
// then be reported as leaked by a module LeakSanitizer can no longer name.
bool some_display_reachable() {
#if defined(__APPLE__) || defined(_WIN32) || defined(__EMSCRIPTEN__)
    return true;  // their own window systems (the page: its canvas), always there
#else
    const char* x11 = std::getenv("DISPLAY");
    return (x11 && *x11) || wayland_display_reachable();
#endif
}

// GLFW 3.4 tries Wayland before X11, and where no compositor runs, libwayland-client writes
// "error: XDG_RUNTIME_DIR is invalid or not set in the environment." to stderr by itself: a line
// that reads as a failure on a good run. Where no Wayland display can be reached, X11 alone is
// asked for; its own failure (a DISPLAY with no server) still reaches on_error.
void choose_platform() {
#ifdef GLFW_PLATFORM  // the init hint exists from GLFW 3.4 on; 3.3 knows X11 alone here
    if (!wayland_display_reachable() && glfwPlatformSupported(GLFW_PLATFORM_X11))
        glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
}

GlfwWindow::Input& input_of(GLFWwindow* window) {
    return *static_cast<GlfwWindow::Input*>(glfwGetWindowUserPointer(window));
}

std::optional<Key> key_of(int glfw_key) {
    static const std::pair<int, Key> kKeys[] = {
        {GLFW_KEY_TAB, Key::tab},
        {GLFW_KEY_C, Key::c},
        {GLFW_KEY_UP, Key::up},
        {GLFW_KEY_EQUAL, Key::equal},
        {GLFW_KEY_KP_ADD, Key::equal},
        {GLFW_KEY_DOWN, Key::down},
        {GLFW_KEY_MINUS, Key::minus},
        {GLFW_KEY_KP_SUBTRACT, Key::minus},
        {GLFW_KEY_N, Key::n},
        {GLFW_KEY_F, Key::f},
        {GLFW_KEY_G, Key::g},
        {GLFW_KEY_M, Key::m},
        {GLFW_KEY_O, Key::o},
        {GLFW_KEY_LEFT_BRACKET, Key::left_bracket},
        {GLFW_KEY_RIGHT_BRACKET, Key::right_bracket},
        {GLFW_KEY_L, Key::l},
        {GLFW_KEY_A, Key::a},
        {GLFW_KEY_P, Key::p},
        {GLFW_KEY_S, Key::s},
        {GLFW_KEY_R, Key::r},
        {GLFW_KEY_H, Key::h},
        {GLFW_KEY_ESCAPE, Key::escape},
        {GLFW_KEY_Q, Key::q},
        {GLFW_KEY_T, Key::t},
        {GLFW_KEY_I, Key::i},
        {GLFW_KEY_K, Key::k},
        {GLFW_KEY_X, Key::x},
        {GLFW_KEY_E, Key::e},
    };
    for (auto [glfw, key] : kKeys)
        if (glfw == glfw_key) return key;
    return std::nullopt;
}

// Shift, Control, Alt, Super and Menu only modify the key pressed with them: alone they say nothing.
bool is_modifier(int glfw_key) {
    return glfw_key >= GLFW_KEY_LEFT_SHIFT && glfw_key <= GLFW_KEY_MENU;
}

// Every key but the modifiers reaches the controller, an unbound one as Key::other with its name
// (where the keyboard layout gives one), so that the console can answer it.
void on_key(GLFWwindow* window, int glfw_key, int scancode, int action, int mods) {
    if (action == GLFW_RELEASE || is_modifier(glfw_key)) return;
    std::optional<Key> key = key_of(glfw_key);
    const char* name = key ? nullptr : glfwGetKeyName(glfw_key, scancode);
    input_of(window).events.push_back(KeyEvent{key.value_or(Key::other), action == GLFW_REPEAT,
                                               (mods & GLFW_MOD_SHIFT) != 0, name ? name : ""});
}

void on_mouse_button(GLFWwindow* window, int button, int action, int /*mods*/) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
    glm::dvec2 cursor;
    glfwGetCursorPos(window, &cursor.x, &cursor.y);
    input_of(window).events.push_back(
        ButtonEvent{button == GLFW_MOUSE_BUTTON_LEFT ? MouseButton::left : MouseButton::right,
                    action == GLFW_PRESS, cursor});
}

void on_cursor(GLFWwindow* window, double x, double y) {
    input_of(window).events.push_back(CursorEvent{{x, y}});
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
    input_of(window).events.push_back(ScrollEvent{dy, dx});
}

void on_window_size(GLFWwindow* window, int width, int height) {
    input_of(window).events.push_back(ResizeEvent{width, height});
}

void on_framebuffer_size(GLFWwindow* window, int, int) {
    input_of(window).repaint = true;
}
void on_refresh(GLFWwindow* window) {
    input_of(window).repaint = true;
}

}  // namespace

GlfwWindow::GlfwWindow(const char* title, int width, int height) : input_(std::make_unique<Input>()) {
    if (!some_display_reachable())
        throw WindowError(WindowError::Kind::no_display, "neither DISPLAY nor WAYLAND_DISPLAY names a display");
    glfwSetErrorCallback(on_error);
    choose_platform();
    if (!glfwInit()) throw WindowError(WindowError::Kind::no_display, g_last_description);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (!window_) {  // GLFW started, so the display is there: it is its OpenGL that failed
        std::string why = g_last_description;
        bool missing = g_last_error == GLFW_API_UNAVAILABLE;  // e.g. "GLX: GLX extension not found"
        glfwTerminate();
        throw WindowError(missing ? WindowError::Kind::gl_missing : WindowError::Kind::gl_too_old, why);
    }
    glfwSetWindowUserPointer(window_, input_.get());
    glfwSetKeyCallback(window_, on_key);
    glfwSetMouseButtonCallback(window_, on_mouse_button);
    glfwSetCursorPosCallback(window_, on_cursor);
    glfwSetScrollCallback(window_, on_scroll);
    glfwSetWindowSizeCallback(window_, on_window_size);
    glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
    glfwSetWindowRefreshCallback(window_, on_refresh);
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

gl::GlLoader GlfwWindow::loader() {
    return glfwGetProcAddress;
}

std::string GlfwWindow::display_name() {
    for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY"})
        if (const char* name = std::getenv(variable); name && *name) return name;
    return "";
}

std::vector<Event> GlfwWindow::wait_events(double timeout_seconds) {
    if (timeout_seconds < 0.0)
        glfwWaitEvents();
    else
        glfwWaitEventsTimeout(timeout_seconds);
    return std::exchange(input_->events, {});
}

bool GlfwWindow::needs_repaint() {
    return std::exchange(input_->repaint, false);
}

bool GlfwWindow::should_close() const {
    return glfwWindowShouldClose(window_);
}
void GlfwWindow::close() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

glm::ivec2 GlfwWindow::framebuffer_size() const {
    glm::ivec2 size;
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 GlfwWindow::window_size() const {
    glm::ivec2 size;
    glfwGetWindowSize(window_, &size.x, &size.y);
    return size;
}

void GlfwWindow::set_title(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}
void GlfwWindow::set_size(glm::ivec2 size) {
    glfwSetWindowSize(window_, size.x, size.y);
}
void GlfwWindow::swap_buffers() {
    glfwSwapBuffers(window_);
}

}  // namespace phonglab::app
