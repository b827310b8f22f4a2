// The conformant level's edge latitude (raster_ties.h says what it bounds).
#include "core/raster/raster_ties.h"

#include <cmath>

namespace phonglab {

double conformant_edge_latitude(int subpixel_bits) {
    double half_step = std::ldexp(0.5, -subpixel_bits);
    return std::sqrt(2.0) * (half_step + kTriangleTieDistance);
}

}  // namespace phonglab
