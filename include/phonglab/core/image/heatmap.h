// A heat map of two images' differences scaled to their largest, with that scale drawn on it.
#pragma once

#include <string>

#include "phonglab/core/image/image.h"

namespace phonglab {

struct HeatMap {
    Image image;
    int largest = 0;     // the largest RGB difference at a pixel covered in both or in neither (1/255)
    std::string legend;  // the scale in words, as the image shows it
};

// Per pixel the largest RGB difference, black (equal) through red to yellow at the largest difference
// of the pair; pixels covered in one image only are blue. In the top left corner, on a grey box, the
// ramp and the largest difference "N/255" in a 3×5 pixel font, each font pixel k×k with k the
// image's shorter side / 256 (at least 1; no legend where it does not fit).
// Throws std::invalid_argument when the sizes differ.
HeatMap difference_heatmap_scaled(const Image& a, const Image& b);

}  // namespace phonglab
