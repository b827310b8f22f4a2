// The scale bar of the views of a factor (the attenuation, N·L; term_view.h): a grey ramp from black
// to white, the factor's values at its ends and middle under it and what it is above, in the first
// corner (bottom left, bottom right, top right, top left) clear of the scene and of the help's text.
// The viewer's window only: render's PNG of a term view has none.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/app/viewer/help_layout.h"
#include "phonglab/app/viewer/scene_mask.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

inline constexpr int kScaleBarLevels = 256;  // one column per 8-bit grey

struct ScaleBar {
    glm::ivec2 ramp_origin;          // the ramp's top left, framebuffer pixels from the top left
    int column_width;                // pixels per grey level
    int height;                      // the ramp's, in pixels
    std::vector<TextBlock> labels;   // what it is, then the values at grey 0, 1/2 and 1
};

// The bar for `scene` in a framebuffer of `size`, clear of what `mask` marks and of the text `taken`
// (a line of text from it); none outside the factor views or where no corner has room.
std::optional<ScaleBar> term_scale_bar(const Scene& scene, glm::ivec2 size, float pixels_per_point,
                                       const MeasureText& measure, const SceneMask& mask,
                                       const std::vector<TextBlock>& taken);

}  // namespace phonglab::app
