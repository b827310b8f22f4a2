// One frame of the viewer, as the window shows it and as the bench times it (viewer_frames_bench.cpp): the
// scene (with the N kept while a drag lasts, drag_frame.h) and over it the help, or the no-lights
// hint, placed where the scene is not (help_layout.h).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/help_layout.h"
#include "phonglab/app/viewer/scene_mask.h"
#include "phonglab/app/viewer/term_scale_bar.h"
#include "phonglab/gl/renderer.h"
#include "phonglab/gl/text_overlay.h"

namespace phonglab::app {

class ViewerFrame {
public:
    // Both live in the current context, and outlive this.
    ViewerFrame(gl::Renderer& renderer, gl::TextOverlay& overlay) : renderer_(renderer), overlay_(overlay) {}

    // Draws into the bound framebuffer of `size` pixels and waits for it to finish (glFinish);
    // `pixels_per_point`: framebuffer pixels per window pixel; `settled`: the mouse rests in a drag;
    // `after_scene`: called once the scene is drawn, before any text goes over it (the inspector reads
    // the frame there); `view_lines`: asked after it, so that they are this frame's (a term view, an
    // inspected pixel), shown in the help's place or with the help, opening its status block.
    // Returns how long that took, in milliseconds.
    double draw(const ViewerState& state, glm::ivec2 size, float pixels_per_point, bool settled = false,
                const std::function<void()>& after_scene = {},
                const std::function<std::vector<std::string>()>& view_lines = {});

    // The term view's scale bar the last frame drew (term_scale_bar.h), or none.
    const std::optional<ScaleBar>& scale_bar() const { return scale_bar_; }

private:
    void draw_text(const ViewerState& state, const Scene& drawn, glm::ivec2 size, float pixels_per_point,
                   const std::vector<std::string>& view_lines);
    const SceneMask& mask_of(const Scene& scene, glm::ivec2 size);
    const std::vector<gl::TextPlacement>& laid_out(const HelpText& text, const Scene& drawn, glm::ivec2 size,
                                                   float scale);

    // The text's placement, kept while the text, the window and where the scene lies stay the same:
    // laying it out measures and tries every corner at every size, each frame it would cost more
    // than drawing the letters does. Its blocks' corners are the next layout's first choice.
    struct Layout {
        HelpText text;
        glm::ivec2 size;
        float scale;
        std::size_t mask;  // mask_count_ when it was laid out
        std::vector<TextBlock> blocks;
        std::vector<gl::TextPlacement> placed;
    };
    std::optional<Layout> laid_out_;
    std::optional<ScaleBar> scale_bar_;
    std::size_t mask_count_ = 0;  // how many different masks were worked out

    gl::Renderer& renderer_;
    gl::TextOverlay& overlay_;
    SceneMask mask_;
    Scene mask_scene_;
    glm::ivec2 mask_size_{-1};
};

}  // namespace phonglab::app
