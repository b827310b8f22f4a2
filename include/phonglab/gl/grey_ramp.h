// The term views' scale bar's ramp (the viewer's term_scale_bar.h places it): greys from black to
// white left to right, drawn with scissored clears, so that each column is its grey exactly and no
// program is needed. Needs a current context whose GL a gl::Renderer loaded.
#pragma once

#include <glm/vec2.hpp>

namespace phonglab::gl {

// `levels` columns, column i grey i/(levels - 1), each `column_width` pixels wide and `height` high,
// the first's top left at `origin` (pixels from the framebuffer's top left), inside a one-pixel white
// frame (the black end would not show on the black background); alpha 1, the depth left alone. In
// the bound framebuffer of `framebuffer_height` rows. Leaves the scissor test and clear colour as found.
void draw_grey_ramp(glm::ivec2 origin, int levels, int column_width, int height, int framebuffer_height);

}  // namespace phonglab::gl
