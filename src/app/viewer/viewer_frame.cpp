#include "phonglab/app/viewer/viewer_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "phonglab/app/viewer/drag_frame.h"
#include "phonglab/app/viewer/help_layout.h"
#include "phonglab/core/scene/term_view.h"
#include "phonglab/gl/grey_ramp.h"

namespace phonglab::app {
namespace {

// stb_easy_font's glyphs are 7 px high: the help doubles them where the window has room (help_layout.h).
constexpr float kHelpScale = 2.0f;

std::vector<gl::TextPlacement> placements(const std::vector<TextBlock>& blocks) {
    std::vector<gl::TextPlacement> placed;
    for (const TextBlock& block : blocks) placed.push_back({block.text, block.origin, block.scale});
    return placed;
}

// The view's lines first, so that they stay longest where the status gives way, then a blank line
// and the status without the lines it already had (the term view's).
HelpText with_view_lines(HelpText help, const std::vector<std::string>& view_lines) {
    std::vector<std::string> status;
    for (const std::string& line : view_lines)
        if (std::find(help.status.begin(), help.status.end(), line) == help.status.end()) status.push_back(line);
    if (status.empty()) return help;
    status.push_back("");
    status.insert(status.end(), help.status.begin(), help.status.end());
    help.status = std::move(status);
    return help;
}

}  // namespace

double ViewerFrame::draw(const ViewerState& state, glm::ivec2 size, float pixels_per_point, bool settled,
                         const std::function<void()>& after_scene,
                         const std::function<std::vector<std::string>()>& view_lines) {
    auto start = std::chrono::steady_clock::now();
    Scene drawn = scene_to_draw(state, renderer_.drawn_tessellation(), settled);
    renderer_.set_marker_style({.for_viewer = true, .selected = state.light});
    renderer_.set_object_drawing(state.ray_cast ? gl::ObjectDrawing::ray_cast : gl::ObjectDrawing::mesh);
    renderer_.draw(drawn, size.x, size.y);
    if (after_scene) after_scene();
    draw_text(state, drawn, size, pixels_per_point, view_lines ? view_lines() : std::vector<std::string>{});
    renderer_.finish();
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return ms;
}

// Where the scene is on screen, worked out again only when the scene or the size changed; counted as
// new only where its cells changed.
const SceneMask& ViewerFrame::mask_of(const Scene& scene, glm::ivec2 size) {
    if (!(mask_scene_ == scene) || mask_size_ != size) {
        SceneMask mask = scene_on_screen(scene, size);
        if (!(mask == mask_)) ++mask_count_;  // a colour step, or a turn that moves no cell: no new layout
        mask_ = std::move(mask);
        mask_scene_ = scene;
        mask_size_ = size;
    }
    return mask_;
}

// The text laid out where the scene is not, again only when the text, the window or the mask changed.
const std::vector<gl::TextPlacement>& ViewerFrame::laid_out(const HelpText& text, const Scene& drawn,
                                                            glm::ivec2 size, float scale) {
    const SceneMask& mask = mask_of(drawn, size);
    if (!laid_out_ || !(laid_out_->text == text) || laid_out_->size != size || laid_out_->scale != scale ||
        laid_out_->mask != mask_count_) {
        std::vector<TextBlock> blocks = help_layout(text, size, scale, gl::TextOverlay::measure, mask,
                                                    laid_out_ ? laid_out_->blocks : std::vector<TextBlock>{});
        std::vector<gl::TextPlacement> placed = placements(blocks);
        laid_out_ = Layout{text, size, scale, mask_count_, std::move(blocks), std::move(placed)};
    }
    return laid_out_->placed;
}

// The help with the view's lines opening its status, or without it the no-lights hint or else the
// view's lines, and a factor view's scale bar where neither is, over the untouched image.
void ViewerFrame::draw_text(const ViewerState& state, const Scene& drawn, glm::ivec2 size,
                            float pixels_per_point, const std::vector<std::string>& view_lines) {
    float scale = kHelpScale * pixels_per_point;
    HelpText text;
    if (state.help)
        text = with_view_lines(help_text(state, {renderer_.drawn_tessellation()}), view_lines);
    else if (std::string hint = no_lights_hint(state); !hint.empty())
        text = {{hint}, {}, {}};
    else if (!view_lines.empty())
        text = {view_lines, {}, {}};
    std::vector<gl::TextPlacement> placed;
    if (!text.status.empty()) placed = laid_out(text, drawn, size, scale);
    scale_bar_.reset();
    if (term_grey_scale(drawn))  // only then the mask: a frame without text need not work it out
        scale_bar_ = term_scale_bar(drawn, size, pixels_per_point, gl::TextOverlay::measure, mask_of(drawn, size),
                                    placed.empty() ? std::vector<TextBlock>{} : laid_out_->blocks);
    if (scale_bar_) {
        gl::draw_grey_ramp(scale_bar_->ramp_origin, kScaleBarLevels, scale_bar_->column_width, scale_bar_->height,
                           size.y);
        for (const TextBlock& label : scale_bar_->labels) placed.push_back({label.text, label.origin, label.scale});
    }
    if (!placed.empty()) overlay_.draw(placed, size.x, size.y);
}

}  // namespace phonglab::app
