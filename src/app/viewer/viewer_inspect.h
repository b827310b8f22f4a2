// The viewer's pixel inspector (I): the inspect command's breakdown of the pixel under the cursor,
// for the console, and a few lines of it for the window.
#pragma once

#include <string>
#include <vector>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// Fills `console` and `screen` for the pixel (x, row), row 0 at the top, of the width×height frame
// the GPU just drew (`frame`, top row first); false, with a line saying so, where the pixel sees no
// object or lies outside the frame.
bool inspect_in_viewer(const Scene& scene, const Image& frame, int x, int row, std::string& console,
                       std::vector<std::string>& screen);

}  // namespace phonglab::app
