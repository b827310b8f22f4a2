#include "phonglab/app/viewer/imgui_panel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <dlfcn.h>

#include <glad/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

// From 1.87 on Dear ImGui takes input as a queue of events; 1.86 (Debian 12) reads the mouse's
// state once a frame, so a press and its release within one frame are kept as a press there.
#if IMGUI_VERSION_NUM >= 18700
#define PHONGLAB_IMGUI_INPUT_EVENTS 1
#endif

// The OpenGL 3 back end's own loader (gl3w, inside libimgui.a) finds GL through libGL.so.1, whose
// functions reach the context made current through GLX or EGL (libglvnd dispatches both), not an
// OSMesa one. Its second entry point loads them again through the context's own GetProcAddress.
extern "C" int imgl3wInit2(phonglab::gl::GlLoader get_proc);

namespace phonglab::app {

namespace {

// The draw lists' vertices end to end, each with the rows its triangles span (display coordinates,
// y down): what the panel drew last, to find what changed.
struct DrawnVertices {
    std::vector<ImDrawVert> vertices;
    std::vector<float> top, bottom;  // per vertex: its triangles' highest and lowest row
    std::size_t indices = 0;         // how many indices drew them
    glm::vec2 display{0.0f};

    explicit DrawnVertices(const ImDrawData& data) : display(data.DisplaySize.x, data.DisplaySize.y) {
        for (int l = 0; l < data.CmdListsCount; ++l) {
            const ImDrawList& list = *data.CmdLists[l];
            std::size_t first = vertices.size();
            vertices.insert(vertices.end(), list.VtxBuffer.Data, list.VtxBuffer.Data + list.VtxBuffer.Size);
            top.resize(vertices.size(), 1e30f);
            bottom.resize(vertices.size(), -1e30f);
            for (const ImDrawCmd& cmd : list.CmdBuffer)
                for (unsigned t = 0; t + 2 < cmd.ElemCount; t += 3) {
                    std::size_t v[3];
                    float low = 1e30f, high = -1e30f;
                    for (int k = 0; k < 3; ++k) {
                        v[k] = first + cmd.VtxOffset + list.IdxBuffer[static_cast<int>(cmd.IdxOffset + t) + k];
                        low = std::min(low, vertices[v[k]].pos.y);
                        high = std::max(high, vertices[v[k]].pos.y);
                    }
                    for (std::size_t k : v) {
                        top[k] = std::min(top[k], low);
                        bottom[k] = std::max(bottom[k], high);
                    }
                }
            indices += static_cast<std::size_t>(list.IdxBuffer.Size);
        }
    }
    DrawnVertices() = default;
};

bool same_vertex(const ImDrawVert& a, const ImDrawVert& b) {
    return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

// The rows [top, bottom) where what `now` draws can differ from what `before` drew: those of every
// triangle of a vertex between the first that differs from the start and the last from the end
// (a value's text grown by a glyph shifts every vertex after it, not what they draw). Empty where
// nothing differs; everything where the window or the triangles' count changed.
std::pair<float, float> changed_rows(const DrawnVertices& before, const DrawnVertices& now) {
    if (before.display != now.display || before.vertices.empty()) return {0.0f, now.display.y};
    std::size_t n0 = before.vertices.size(), n1 = now.vertices.size(), shorter = std::min(n0, n1);
    std::size_t first = 0;
    while (first < shorter && same_vertex(before.vertices[first], now.vertices[first])) ++first;
    if (first == shorter && n0 == n1 && before.indices == now.indices) return {0.0f, 0.0f};
    std::size_t from_end = 0;
    while (from_end < shorter - first && same_vertex(before.vertices[n0 - 1 - from_end], now.vertices[n1 - 1 - from_end]))
        ++from_end;
    float top = 1e30f, bottom = -1e30f;
    for (const auto* drawn : {&before, &now})
        for (std::size_t v = first; v + from_end < drawn->vertices.size(); ++v) {
            top = std::min(top, drawn->top[v]);
            bottom = std::max(bottom, drawn->bottom[v]);
        }
    if (top > bottom) return {0.0f, now.display.y};  // the triangles' count changed, not their vertices
    return {std::max(0.0f, std::floor(top) - 1.0f), std::min(now.display.y, std::ceil(bottom) + 1.0f)};
}

}  // namespace

struct ImguiPanel::Input {
    glm::dvec2 cursor{-1.0};
    int scene_width = 0;
    bool held[2] = {false, false};  // a press that began over the strip, by MouseButton
    bool pressed[2] = {false, false};  // pressed since the last frame (a click within one frame counts)
    float wheel = 0.0f;
    bool on_grid = true;  // the colours on the lab's 0.1 grid
    std::chrono::steady_clock::time_point last_frame = std::chrono::steady_clock::now();
    // The panel's pixels, drawn again only where its draw lists change (drawn by llvmpipe, the whole
    // strip's quads cost about as much as the scene): a framebuffer of the window's size.
    GLuint framebuffer = 0, colour = 0;
    glm::ivec2 size{0};
    DrawnVertices drawn;  // what it holds
    float background[3] = {0.0f, 0.0f, 0.0f};  // the style's window background, opaque
};

namespace {

// Whether libGL.so.1's functions reach the current context, as the back end's loader needs.
bool libgl_reaches_the_context() {
    void* libgl = dlopen("libGL.so.1", RTLD_LAZY | RTLD_LOCAL);
    if (!libgl) return false;
    using GetString = const GLubyte* (*)(GLenum);
    auto get_string = reinterpret_cast<GetString>(dlsym(libgl, "glGetString"));
    bool reaches = get_string && get_string(GL_VERSION) != nullptr;
    dlclose(libgl);
    return reaches;
}

std::string widget_label(const PanelValue& v) {
    // "###id": the widget's identity is its id alone, so that a label that gains or loses "(default)"
    // keeps the item held under the cursor.
    return v.label + (v.filled_in ? " (default)" : "") + "###" + v.id;
}

// One value's widget; true, with `v` changed, where it was edited in this frame.
bool edit(PanelValue& v, bool on_grid) {
    std::string label = widget_label(v);
    switch (v.control) {
        case PanelControl::colour: {
            float rgb[3] = {float(v.value.r), float(v.value.g), float(v.value.b)};
            if (!ImGui::ColorEdit3(label.c_str(), rgb, ImGuiColorEditFlags_Float)) return false;
            for (int c = 0; c < 3; ++c) {
                double value = std::clamp(double(rgb[c]), 0.0, 1.0);
                // Only a channel that moved is snapped: the others keep what the file holds.
                if (rgb[c] != float(v.value[c])) v.value[c] = on_grid ? std::round(value * 10.0) / 10.0 : value;
            }
            return true;
        }
        case PanelControl::slider: {
            if (v.whole) {
                int whole = int(v.value.x);
                if (!ImGui::SliderInt(label.c_str(), &whole, int(v.low), int(v.high), "%d", ImGuiSliderFlags_NoInput))
                    return false;
                v.value.x = whole;
                return true;
            }
            float value = float(v.value.x);
            int flags = ImGuiSliderFlags_NoInput | (v.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
            if (!ImGui::SliderFloat(label.c_str(), &value, float(v.low), float(v.high), "%.4g", flags)) return false;
            v.value.x = value;
            return true;
        }
        case PanelControl::choice: {
            int index = int(v.value.x);
            std::vector<const char*> words;
            for (const std::string& word : v.choices) words.push_back(word.c_str());
            if (!ImGui::Combo(label.c_str(), &index, words.data(), int(words.size()))) return false;
            v.value.x = index;
            return true;
        }
        case PanelControl::toggle: {
            bool on = v.value.x != 0.0;
            if (!ImGui::Checkbox(label.c_str(), &on)) return false;
            v.value.x = on ? 1 : 0;
            return true;
        }
        case PanelControl::tessellation: {
            bool automatic = v.value.x == 0.0;
            // One row: "auto" ticked draws the N it resolves to, shown greyed in the slider.
            std::string tick = "auto###auto" + v.id;
            if (ImGui::Checkbox(tick.c_str(), &automatic)) {
                v.value.x = automatic ? 0.0 : std::max(v.value.y, v.low);
                return true;
            }
            ImGui::SameLine();
            ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::GetItemRectSize().x - ImGui::GetStyle().ItemSpacing.x);
            ImGui::BeginDisabled(automatic);
            int n = automatic ? int(v.value.y) : int(v.value.x);
            bool moved = ImGui::SliderInt(label.c_str(), &n, int(v.low), int(v.high), "%d",
                                          ImGuiSliderFlags_NoInput | ImGuiSliderFlags_Logarithmic);
            ImGui::EndDisabled();
            if (moved) v.value.x = n;
            return moved;
        }
    }
    return false;
}

}  // namespace

ImguiPanel::ImguiPanel(gl::GlLoader loader) : input_(std::make_unique<Input>()) {
    if (!libgl_reaches_the_context())
        throw gl::GlError("Dear ImGui's OpenGL 3 back end reaches GL through libGL.so.1, which does not reach "
                          "this context (an OSMesa one): no panel here");
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the panel's place is fixed: nothing to remember in an imgui.ini
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    // The strip's background is a clear of its framebuffer (render), not a blended quad: drawn by
    // llvmpipe, the quad cost more than the widgets.
    const ImVec4& background = style.Colors[ImGuiCol_WindowBg];
    input_->background[0] = background.x;
    input_->background[1] = background.y;
    input_->background[2] = background.z;
    style.Colors[ImGuiCol_WindowBg].w = 0.0f;
    style.ItemSpacing.y = 2.0f;  // every value in 800 rows, with the camera's last
    style.FramePadding.y = 2.0f;
    if (!ImGui_ImplOpenGL3_Init("#version 330 core") || imgl3wInit2(loader) != 0) {
        ImGui::DestroyContext();
        throw gl::GlError("Dear ImGui's OpenGL 3 back end cannot load OpenGL 3.3 in this context: no panel here");
    }
}

ImguiPanel::~ImguiPanel() {
    glDeleteFramebuffers(1, &input_->framebuffer);
    glDeleteTextures(1, &input_->colour);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
}

bool ImguiPanel::take(const Event& event, int scene_width) {
    Input& in = *input_;
    in.scene_width = scene_width;
    bool over = in.cursor.x >= scene_width;
    bool holding = in.held[0] || in.held[1];
#ifdef PHONGLAB_IMGUI_INPUT_EVENTS
    ImGuiIO& io = ImGui::GetIO();
#endif
    if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
        in.cursor = cursor->cursor;
#ifdef PHONGLAB_IMGUI_INPUT_EVENTS
        io.AddMousePosEvent(float(in.cursor.x), float(in.cursor.y));
#endif
        return holding;
    }
    if (const auto* button = std::get_if<ButtonEvent>(&event)) {
        in.cursor = button->cursor;
        int b = button->button == MouseButton::left ? 0 : 1;
        bool mine = button->pressed ? button->cursor.x >= scene_width : in.held[b];
        if (!mine) return false;
        in.held[b] = button->pressed;
        in.pressed[b] = in.pressed[b] || button->pressed;
#ifdef PHONGLAB_IMGUI_INPUT_EVENTS
        io.AddMousePosEvent(float(in.cursor.x), float(in.cursor.y));
        io.AddMouseButtonEvent(b, button->pressed);
#endif
        return true;
    }
    if (const auto* scroll = std::get_if<ScrollEvent>(&event); scroll && (over || holding)) {
#ifdef PHONGLAB_IMGUI_INPUT_EVENTS
        io.AddMouseWheelEvent(0.0f, float(scroll->dy));
#else
        in.wheel += float(scroll->dy);
#endif
        return true;
    }
    return false;
}

bool ImguiPanel::wants_frames() const {
    return input_->cursor.x >= input_->scene_width || input_->held[0] || input_->held[1] ||
           ImGui::IsAnyItemActive();
}

std::vector<PanelValue> ImguiPanel::build(const std::vector<PanelValue>& values, glm::ivec2 window_size,
                                          float pixels_per_point) {
    Input& in = *input_;
    ImGuiIO& io = ImGui::GetIO();
    auto now = std::chrono::steady_clock::now();
    io.DeltaTime = std::max(1e-4f, std::chrono::duration<float>(now - in.last_frame).count());
    in.last_frame = now;
    io.DisplaySize = ImVec2(float(window_size.x), float(window_size.y));
    io.DisplayFramebufferScale = ImVec2(pixels_per_point, pixels_per_point);
#ifndef PHONGLAB_IMGUI_INPUT_EVENTS
    io.MousePos = ImVec2(float(in.cursor.x), float(in.cursor.y));
    for (int b = 0; b < 2; ++b) io.MouseDown[b] = in.held[b] || in.pressed[b];
    io.MouseWheel = std::exchange(in.wheel, 0.0f);
#endif
    in.pressed[0] = in.pressed[1] = false;
    ImGui_ImplOpenGL3_NewFrame();  // builds the font atlas's texture on the first frame
    ImGui::NewFrame();

    float left = float(window_size.x - kWidth);
    ImGui::SetNextWindowPos(ImVec2(left, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(float(kWidth), float(window_size.y)));
    ImGui::Begin("values", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Checkbox("colours on the 0.1 grid (E hides the panel)", &in.on_grid);
    ImGui::PushItemWidth(float(kWidth) * 0.48f);
    std::vector<PanelValue> changed;
    std::string group;
    for (PanelValue v : values) {
        if (v.group != group) {
            group = v.group;
            ImGui::TextDisabled("%s", group.c_str());
            ImGui::Separator();
        }
        if (edit(v, in.on_grid)) changed.push_back(v);
    }
    ImGui::PopItemWidth();
    ImGui::End();
    ImGui::Render();
    return changed;
}

void ImguiPanel::render() {
    Input& in = *input_;
    ImDrawData& data = *ImGui::GetDrawData();
    glm::ivec2 size(std::lround(data.DisplaySize.x * data.FramebufferScale.x),
                    std::lround(data.DisplaySize.y * data.FramebufferScale.y));
    GLint target = 0;  // the window's framebuffer, or the bench's
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    if (size != in.size) {
        if (!in.framebuffer) glGenFramebuffers(1, &in.framebuffer);
        if (!in.colour) glGenTextures(1, &in.colour);
        glBindTexture(GL_TEXTURE_2D, in.colour);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glBindFramebuffer(GL_FRAMEBUFFER, in.framebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.colour, 0);
        in.size = size;
        in.drawn = {};
    }
    // Only the rows where the panel changed are drawn again: the values a drag or a key changes.
    DrawnVertices now(data);
    auto [top, bottom] = changed_rows(in.drawn, now);
    if (top < bottom) {
        float scale = data.FramebufferScale.y;
        glBindFramebuffer(GL_FRAMEBUFFER, in.framebuffer);
        glEnable(GL_SCISSOR_TEST);
        int low = static_cast<int>(std::lround(size.y - bottom * scale)), high = static_cast<int>(std::lround(size.y - top * scale));
        glScissor(0, low, size.x, high - low);
        glClearColor(in.background[0], in.background[1], in.background[2], 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        for (int l = 0; l < data.CmdListsCount; ++l)  // each command clipped to the rows: the back end scissors to them
            for (ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer) {
                cmd.ClipRect.y = std::max(cmd.ClipRect.y, top + data.DisplayPos.y);
                cmd.ClipRect.w = std::min(cmd.ClipRect.w, bottom + data.DisplayPos.y);
            }
        ImGui_ImplOpenGL3_RenderDrawData(&data);
        in.drawn = std::move(now);
    }
    // The strip alone: left of it is the scene's.
    int left = size.x - static_cast<int>(std::lround(kWidth * data.FramebufferScale.x));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, in.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(left, 0, size.x, size.y, left, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

}  // namespace phonglab::app
