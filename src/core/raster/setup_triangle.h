// Triangle setup, as llvmpipe's lp_setup_tri.c: a clipped polygon's fan of triangles taken to window
// space, snapped, culled, and scanned (raster_scan.h) with their depth and varyings interpolated,
// with the coverage ties of the exact and the conformant level. Private to the rasterizer.
#pragma once

#include "core/raster/rasterizer.h"
#include "core/raster/raster_clip.h"

namespace phonglab::raster {

// The clipped polygon as a fan around its first vertex, each triangle set up on its own as
// llvmpipe receives them from the draw module.
void fill_polygon(const ClipPolygon& polygon, const RasterState& state, const FragmentShader& shader);

}  // namespace phonglab::raster
