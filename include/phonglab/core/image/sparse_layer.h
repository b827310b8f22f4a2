// A layer of a render's other outcomes kept as its differences from the image: the ties mark a few
// per cent of the pixels, so a layer costs memory in proportion to its ties (docs/memory.md), not
// four bytes a pixel. Dense where a caller needs the whole layer (resolve_ties, the web page).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "phonglab/core/image/image.h"

namespace phonglab {

using Rgba = std::array<std::uint8_t, 4>;

struct SparseLayer {
    struct Entry {
        std::uint32_t index;  // y · width + x, top row first
        Rgba colour;          // differs from the image's pixel there
    };
    int width = 0, height = 0;
    std::vector<Entry> entries;  // by index, each pixel once
};

// The pixels where `layer` differs from `image`. Throws std::invalid_argument when the sizes differ.
SparseLayer sparse_layer(const Image& image, const Image& layer);

// The layer in full: its entries over a copy of `image`. Throws std::invalid_argument when the
// sizes differ.
Image dense_layer(const SparseLayer& layer, const Image& image);

// The same layer against another image of its size: where the two images differ, the layer's pixel
// was `from`'s unless an entry says otherwise.
SparseLayer rebased(const SparseLayer& layer, const Image& from, const Image& to);

// The layer's colour at (x, y), top row first: its entry there, else the image's pixel.
Rgba layer_pixel(const SparseLayer& layer, const Image& image, int x, int y);

// Pixels where any layer has an entry: the ties the layers mark.
std::size_t count_marked(const std::vector<SparseLayer>& layers);

}  // namespace phonglab
