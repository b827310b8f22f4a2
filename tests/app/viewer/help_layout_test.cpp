// The help's layout: the status whole at every size down to 320×240, the keys as far as they fit.
#include "catch_compat.h"
#include <cmath>

#include "phonglab/app/viewer/help_layout.h"

namespace phonglab::app {
namespace {

// stb_easy_font's proportions: about 6 units a character, 12 a line.
glm::vec2 monospaced(const std::string& text) {
    float widest = 0.0f, width = 0.0f, lines = 1.0f;
    for (char c : text) {
        if (c == '\n') {
            lines += 1.0f;
            width = 0.0f;
        } else {
            width += 6.0f;
        }
        widest = std::max(widest, width);
    }
    return {widest, 12.0f * lines};
}

// `tuning`: after K, the material's lines in the light colours' place (one more line).
HelpText sample(bool tuning = false) {
    Scene scene = default_scene();
    scene.object.shape = Shape::sphere;  // its status line is the widest
    ViewerState s = initial_state(scene, 800);
    s.tuning_coefficient = tuning;
    return help_text(s, {42});
}

std::string all_text(const std::vector<TextBlock>& blocks) {
    std::string text;
    for (const TextBlock& b : blocks) text += b.text + "\n";
    return text;
}

}  // namespace

TEST_CASE("the help fits every window from 320x240 up, the status always whole", "[help]") {
    bool tuning = GENERATE(false, true);
    HelpText help = sample(tuning);
    INFO((tuning ? "after K" : "after C"));
    for (glm::ivec2 size : {glm::ivec2(800, 800), glm::ivec2(640, 480), glm::ivec2(400, 300),
                            glm::ivec2(320, 240), glm::ivec2(1920, 1080)}) {
        std::vector<TextBlock> blocks = help_layout(help, size, 2.0f, monospaced);
        INFO(size.x << "x" << size.y);
        REQUIRE_FALSE(blocks.empty());
        for (const TextBlock& b : blocks) {
            glm::vec2 extent = b.origin + b.scale * monospaced(b.text);
            CHECK(b.origin.x >= 0.0f);
            CHECK(extent.x <= size.x);
            CHECK(extent.y <= size.y);
            CHECK(b.scale >= 1.0f);
        }
        std::string text = all_text(blocks);
        for (const std::string& line : help.status) CHECK(text.find(line) != std::string::npos);
        bool every_key = text.find(help.keys.back()) != std::string::npos ||
                         text.find(help.short_keys.back()) != std::string::npos;
        CHECK(every_key);  // down to 320×240 no key is left out
    }
    CHECK(help_layout(help, {800, 800}, 2.0f, monospaced).front().scale == 2.0f);
    CHECK(help_layout(help, {320, 240}, 2.0f, monospaced).front().scale == 1.0f);
}

TEST_CASE("below 320x240 the keys give way before the status does", "[help]") {
    HelpText help = sample();
    std::string text = all_text(help_layout(help, {300, 160}, 2.0f, monospaced));
    for (const std::string& line : help.status) CHECK(text.find(line) != std::string::npos);
    CHECK(text.find("(more keys in a larger window)") != std::string::npos);
}

}  // namespace phonglab::app

namespace phonglab::app {

TEST_CASE("the help stays clear of the egg and the markers at every window size from 320x240", "[help]") {
    for (glm::ivec2 size : {glm::ivec2(800, 800), glm::ivec2(640, 480), glm::ivec2(400, 300),
                            glm::ivec2(320, 240), glm::ivec2(1920, 1080), glm::ivec2(240, 320)}) {
        ViewerState s = initial_state(default_scene(), size.x);
        s.window_height = size.y;
        SceneMask scene = scene_on_screen(s.scene, size);
        std::vector<TextBlock> blocks = help_layout(help_text(s, {52}), size, 2.0f, monospaced, scene);
        INFO(size.x << "x" << size.y);
        REQUIRE_FALSE(blocks.empty());
        std::string text = all_text(blocks);
        CHECK(text.find("theta 60.0  phi 20.0  radius 10.00") != std::string::npos);
        for (const TextBlock& b : blocks)
            CHECK(scene.clear(b.origin, b.origin + b.scale * monospaced(b.text)));
    }
}

TEST_CASE("the scene mask marks the egg in the middle and a marker where it is drawn", "[help]") {
    Scene scene = default_scene();
    SceneMask mask = scene_on_screen(scene, {800, 800});
    CHECK_FALSE(mask.clear({390.0f, 390.0f}, {410.0f, 410.0f}));  // the egg's middle
    CHECK(mask.clear({0.0f, 0.0f}, {100.0f, 100.0f}));            // a corner
    CHECK_FALSE(mask.clear({620.0f, 228.0f}, {632.0f, 242.0f}));  // light 0's marker (626, 235)
    scene.overlays.light_markers = false;
    CHECK(scene_on_screen(scene, {800, 800}).clear({620.0f, 228.0f}, {632.0f, 242.0f}));
    scene.camera.eye = {0.0, 0.0, 2.0};  // inside the egg: it may be anywhere
    CHECK_FALSE(scene_on_screen(scene, {800, 800}).clear({0.0f, 0.0f}, {10.0f, 10.0f}));
}

TEST_CASE("the scene mask is the same for a new colour and differs for a moved light", "[help]") {
    // The viewer lays the help out again only for a different mask (viewer_frame.cpp).
    Scene scene = default_scene();
    SceneMask before = scene_on_screen(scene, {800, 800});
    scene.lights[0].diffuse = {0.1, 0.2, 0.3};
    CHECK(scene_on_screen(scene, {800, 800}) == before);
    scene.lights[0].orbit.theta_deg += 40.0;
    CHECK_FALSE(scene_on_screen(scene, {800, 800}) == before);
    CHECK_FALSE(scene_on_screen(default_scene(), {800, 600}) == before);
}

namespace {

struct Box {
    glm::vec2 low, high;
};
Box letters(const TextBlock& b) { return {b.origin, b.origin + b.scale * monospaced(b.text)}; }

// How far apart two boxes are: the larger of their gaps along x and y (negative where they overlap).
float apart(const Box& a, const Box& b) {
    glm::vec2 gap = glm::max(a.low - b.high, b.low - a.high);
    return std::max(gap.x, gap.y);
}

// The same blocks (texts, sizes) as before, each still clear of the scene where it was, outline included.
bool still_clear(const std::vector<TextBlock>& before, const std::vector<TextBlock>& now, const SceneMask& scene) {
    if (before.empty() || before.size() != now.size()) return false;
    for (std::size_t i = 0; i < before.size(); ++i) {
        float pad = std::ceil(before[i].scale / 2.0f) + 1.0f;
        Box box = letters(before[i]);
        if (before[i].text != now[i].text || before[i].scale != now[i].scale ||
            !scene.clear(box.low - pad, box.high + pad))
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("the help's blocks keep their corners while a light moves and they stay clear", "[help]") {
    int kept = 0, jumps = 0;
    for (glm::ivec2 size : {glm::ivec2(800, 800), glm::ivec2(640, 480), glm::ivec2(1280, 600)}) {
        ViewerState s = initial_state(default_scene(), size.x);
        s.window_height = size.y;
        std::vector<TextBlock> previous;
        for (int step = 0; step < 144; ++step) {  // light 1 twice around, going up and down as it goes
            s.scene.lights[1].orbit.theta_deg = 150.0 + 5.0 * step;
            s.scene.lights[1].orbit.phi_deg = 60.0 * std::sin(step * 0.13);
            SceneMask scene = scene_on_screen(s.scene, size);
            std::vector<TextBlock> blocks = help_layout(help_text(s, {52}), size, 2.0f, monospaced, scene, previous);
            INFO(size.x << "x" << size.y << ", step " << step);
            if (still_clear(previous, blocks, scene)) {
                ++kept;
                for (std::size_t i = 0; i < blocks.size(); ++i) {
                    CHECK(blocks[i].corner == previous[i].corner);
                    CHECK(blocks[i].origin == previous[i].origin);
                }
            } else if (!previous.empty()) {
                ++jumps;
            }
            previous = blocks;
        }
    }
    CHECK(kept > 100);
    CHECK(jumps > 0);  // the path does take corners away
}

TEST_CASE("no two blocks of the help come closer than a line of text", "[help]") {
    int pairs = 0;
    for (int width = 240; width <= 1920; width += 16)  // fine steps: where two blocks just fit side by side
        for (int height : {240, 320, 480, 600, 800, 1080})
            for (int theta = 0; theta < 360; theta += 60)
                for (double phi : {-40.0, 20.0}) {
                    glm::ivec2 size(width, height);
                    ViewerState s = initial_state(default_scene(), size.x);
                    s.window_height = size.y;
                    s.scene.lights[0].orbit.theta_deg = theta;
                    s.scene.lights[0].orbit.phi_deg = phi;
                    std::vector<TextBlock> blocks =
                        help_layout(help_text(s, {52}), size, 2.0f, monospaced, scene_on_screen(s.scene, size));
                    for (std::size_t i = 0; i < blocks.size(); ++i)
                        for (std::size_t j = i + 1; j < blocks.size(); ++j, ++pairs) {
                            float gap = apart(letters(blocks[i]), letters(blocks[j]));
                            float least = help_block_gap(blocks[i].scale, monospaced);
                            if (gap < least) {
                                INFO(width << "x" << height << ", light 0 at theta " << theta << " phi " << phi);
                                CHECK(gap >= least);
                            }
                        }
                }
    CHECK(pairs > 100);
}

}  // namespace phonglab::app
