// The viewer's input handling as a plain function (state, event) → (state, console lines, effects),
// so every key and drag can be tested without a window. The window system only translates its events.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "phonglab/app/viewer/light_drag.h"
#include "phonglab/core/model/orbit.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// The keys the viewer binds, independent of any window library; `other` is any key it does not bind.
// clang-format off
enum class Key {
    tab, c, up, down, equal, minus, n, f, g, m, o, left_bracket, right_bracket, l, a, p, s, r, h, escape, q, t, i, k, x, e,
    other
};
// clang-format on
enum class MouseButton { left, right };

struct KeyEvent {
    Key key;
    bool repeat = false;  // the window system's auto-repeat of a held key
    bool shift = false;   // Shift held: Tab, C, K, A and T go backwards
    std::string name{};   // an unbound key's name as the keyboard shows it ("k", "5"), or empty
};
struct ButtonEvent {
    MouseButton button;
    bool pressed;       // false: released
    glm::dvec2 cursor;  // window coordinates (pixels, y down) at the moment of the click
};
struct CursorEvent {
    glm::dvec2 cursor;
};
struct ScrollEvent {
    double dy;        // notches; positive = away from the user = closer to the object
    double dx = 0.0;  // sideways notches (a touchpad, a tilted wheel): nothing is bound to them
};
struct ResizeEvent {
    int width, height;  // window size in the cursor's coordinates (pix2angle uses the width)
};
// A value the panel changed (panel_model.h): its PanelValue::id and its new PanelValue::value. It
// prints the line its key prints.
struct PanelEvent {
    glm::dvec3 value;
    std::string id;
};
using Event = std::variant<KeyEvent, ButtonEvent, CursorEvent, ScrollEvent, ResizeEvent, PanelEvent>;

// What the controller asks the viewer to do; the viewer prints what came of it.
enum class Effect { save_scene, save_screenshot, quit, inspect_pixel };

enum class Drag { none, light, camera };

inline constexpr int kComponentCount = 9;  // ambient R, G, B, diffuse R, G, B, specular R, G, B
inline constexpr double kMinCameraDistance = 1.0;
inline constexpr double kMaxCameraDistance = 100.0;
inline constexpr double kScrollFactor = 0.9;  // distance × 0.9 per notch towards the object
// While a light is dragged the console says where it is each time θ or φ has moved this far since
// it last said so (and once more where the button is released): a line or two a second, not one a
// pixel.
inline constexpr double kLiveStepDeg = 5.0;

// Where [ and ] are on their ladder: N = round(anchor_n · 2^level), level 0 being the scene's own
// setting (a number, or "auto" that drew anchor_n), so that ] undoes [ exactly, odd N included.
struct TessellationSteps {
    int level = 0;
    int anchor_setting = kAutoTessellation;  // the scene's tessellation when the first key was pressed
    int anchor_n = 0;                        // the N it drew then

    bool operator==(const TessellationSteps&) const = default;
};

// The coarsest N the bracket keys reach: at N = 2 every triangle of the egg is degenerate.
inline constexpr int kMinKeyTessellation = 3;

struct ViewerState {
    Scene scene;
    Scene start_scene;       // what R goes back to
    std::string scene_name;  // where start_scene came from, for R's line: "scene.json", "the default scene"
    Orbit camera;            // scene.camera's eye on its orbit, kept so that dragging never drifts
    int light = 0;           // selected light
    int component = 0;       // selected colour component, 0 … kComponentCount − 1
    // K selects a coefficient (coefficient_keys.h) for the ± keys instead of the colour component; C
    // goes back to the component.
    bool tuning_coefficient = false;
    int coefficient = 0;  // 0 … kCoefficientCount − 1
    Drag drag = Drag::none;
    glm::dvec2 cursor{0.0};  // where the drag last was
    // A light drag's offset from the cursor to the marker and the light's hemisphere, taken when the
    // button went down (light_drag.h).
    LightGrab grab;
    Orbit said_orbit;  // where the console last said the dragged light was (kLiveStepDeg)
    TessellationSteps steps;
    // What the last key that repeats (the ± keys) said, so that a held one that runs into the end of
    // the range says the clamp once and then stays quiet; empty after any other key.
    std::vector<std::string> held_key_lines;
    bool help = false;
    bool panel = true;  // E: the panel of values (panel_model.h) beside the scene
    // The JSON pointers of what the scene file wrote (every leaf, scene_file_pointers in
    // scene_json.h), for the panel to mark the values it left out; none for the default scene.
    std::optional<std::vector<std::string>> file_pointers;
    // X: the object ray-cast with no mesh (gl::ObjectDrawing::ray_cast) instead of drawn from its mesh.
    // How it is drawn, not what: the scene file does not keep it.
    bool ray_cast = false;
    int window_width = 800;
    int window_height = 800;              // with the width, what "auto" tessellation resolves for
    std::vector<int> offered_samples{1};  // the window's GL offers these samples per pixel (A cycles them)
};

struct Update {
    ViewerState state;
    std::vector<std::string> lines;  // console lines, without the newline
    std::vector<Effect> effects;
};

// Light 0 and its ambient R selected, no drag, help off.
ViewerState initial_state(const Scene& scene, int window_width, std::string scene_name = "the scene");

Update handle_event(ViewerState state, const Event& event);

// "ambient.R", "diffuse.G", …
std::string component_name(int component);

// What the ± keys change: "diffuse.G", or with K "k_d.G", "n", "radius".
std::string selection_name(const ViewerState& state);

// light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.70 0.00  specular 1.00 1.00 1.00  [diffuse.G]
std::string colour_line(const ViewerState& state);

// "phonglab — light 0 diffuse.G — 2.3 ms"
std::string window_title(const ViewerState& state, double frame_ms);

// The key list of the help: a line per key ("Tab  next light (Shift: previous)"), or brief: a word
// or two per key ("Tab light"), for packing a few to a line.
std::vector<std::string> key_lines(bool brief);

// What only the renderer knows, for the help: the N it drew. (The frame's time is in the window's
// title, not in the help: a help that changed with every frame's time would redraw its letters
// every frame.)
struct FrameFacts {
    int drawn_tessellation = 0;  // 0: nothing drawn yet
};

// The H overlay's text in parts that its layout may place apart (help_layout.h): the status (the
// selection, its values, the object and its resolved N, the frame time), always shown; the keys in
// full, one per line; and the same keys packed a few to a line for small windows.
struct HelpText {
    std::vector<std::string> status;
    std::vector<std::string> keys;
    std::vector<std::string> short_keys;

    bool operator==(const HelpText&) const = default;
};
HelpText help_text(const ViewerState& state, const FrameFacts& facts);

// What the screen says, with or without the help, when the scene has no lights (two lines; else empty).
std::string no_lights_hint(const ViewerState& state);

// One grid step of a colour value: the next multiple of 0.1 above (steps = +1) or below (−1),
// clamped to [0, 1]; the result is always k/10.0 exactly, so a value on the grid stays on it.
double step_tenths(double value, int steps);

}  // namespace phonglab::app
