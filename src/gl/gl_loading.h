// GL's entry points loaded into this process, and the version checked, before any other gl code
// runs: gl::Renderer does it once in its constructor.
#pragma once

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

// Loads GL through `loader` and checks for 3.3 core; throws GlError saying what the context offers.
void load_gl(GlLoader loader);

}  // namespace phonglab::gl
