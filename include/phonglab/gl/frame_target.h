// The bound framebuffer as a frame's target: begun, waited for, and read back. Public so that the
// bench's comparison renderers begin and read their frames as gl::Renderer does; needs a current
// GL 3.3 core context in which GL is loaded (a gl::Renderer made in it).
#pragma once

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::gl {

// The viewport, the depth test, and the framebuffer cleared to the background with alpha 0 (nothing
// covered yet).
void begin_frame(const Scene& scene, int width, int height);

// Waits until every command so far has finished (for timing frames).
void finish();

// The bound framebuffer's pixels, top row first (glFinish first).
Image read_pixels(int width, int height);

}  // namespace phonglab::gl
