// The viewer's pixel inspector (I): the inspect command's breakdown of the pixel under the cursor,
// for the console, and a few lines of it for the window.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/inspection_change.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/render/inspection_arrows.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/annotation_lines.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::app {

// Fills `console` and `screen` for the pixel (x, row), row 0 at the top, of the width×height frame
// the GPU just drew (`frame`, top row first), and `arrows` with N, V and light `light`'s L and R (or
// H) at the point, as lines to draw with their colours (the screen lists them); false, with a line
// saying so and no arrows, where the pixel sees no object or lies outside the frame; `inspection`
// gets the pixel taken apart (none there).
bool inspect_in_viewer(const Scene& scene, const Image& frame, int x, int row, int light, std::string& console,
                       std::vector<std::string>& screen, std::vector<Arrow>& arrows,
                       std::optional<PixelInspection>& inspection);

// The inspected pixel as a viewer keeps it (the desktop window and the web page alike): which pixel,
// whether it is to be read again, its lines for the window and its arrows. Needs a current GL context.
class ViewerInspector {
public:
    // I with the cursor on `pixel` (row 0 at the top): read from the next frame drawn, or, on the
    // pixel already inspected, the inspector off, its lines and arrows gone (InspectedPixel).
    void select(glm::ivec2 pixel);
    // After the controller's events: the pixel follows the scene and the arrows the selected light,
    // read again after a change once no drag is going on.
    void follow(bool scene_or_light_changed, bool dragging);
    // In the frame's after-scene hook: reads the pixel where it is due, with its breakdown (after I)
    // or what changed there (after a change) to `console`, then draws the arrows (after the
    // read-back, so that the value read is the scene's). True where it read the pixel.
    bool after_scene(gl::Renderer& renderer, const Scene& scene, int light, glm::ivec2 size, std::ostream& console);
    const std::vector<std::string>& screen() const { return screen_; }

private:
    InspectedPixel inspected_;
    std::vector<std::string> screen_;
    gl::AnnotationLines arrow_lines_;
    std::vector<gl::ColouredLines> arrows_;  // the inspected point's N, V, L, R (or H)
};

// The window's lines for the frame just drawn: what a term view shows, then the inspected pixel's.
// Asked after the after-scene hook (ViewerFrame::draw), where the inspector has read this frame.
std::vector<std::string> view_lines(const Scene& scene, const ViewerInspector& inspector);

}  // namespace phonglab::app
