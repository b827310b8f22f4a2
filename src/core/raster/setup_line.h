// Line setup, as llvmpipe's lp_setup_line.c: a clipped segment taken to window space and drawn as
// the diamond-exit parallelogram (one sample) or GL's rectangle (multisampled), each as two triangles
// of the same scan (raster_scan.h), with its line ties. Private to the rasterizer.
#pragma once

#include "core/raster/rasterizer.h"

namespace phonglab::raster {

// The segment a–b, both ends inside the view volume with w > 0.
void draw_line(const RasterVertex& a, const RasterVertex& b, const RasterState& state, const FragmentShader& shader);

}  // namespace phonglab::raster
