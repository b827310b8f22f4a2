// The viewer's pixel inspector (I): the inspect command's breakdown of the pixel under the cursor,
// for the console, and a few lines of it for the window.
#pragma once

#include <string>
#include <vector>

#include "phonglab/core/image/image.h"
#include "phonglab/core/render/inspection_arrows.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// Fills `console` and `screen` for the pixel (x, row), row 0 at the top, of the width×height frame
// the GPU just drew (`frame`, top row first), and `arrows` with N, V and light `light`'s L and R (or
// H) at the point, as lines to draw with their colours (the screen lists them); false, with a line
// saying so and no arrows, where the pixel sees no object or lies outside the frame.
bool inspect_in_viewer(const Scene& scene, const Image& frame, int x, int row, int light, std::string& console,
                       std::vector<std::string>& screen, std::vector<Arrow>& arrows);

}  // namespace phonglab::app
