#include "core/render/tie_layer.h"

#include <algorithm>
#include <cmath>

namespace phonglab {

Rgba TieLayer::image_at(std::uint32_t sample) const {
    Rgba colour;
    std::copy_n(samples_->rgba.begin() + static_cast<std::ptrdiff_t>(sample) * 4, 4, colour.begin());
    return colour;
}

SparseLayer TieLayer::resolved(int count, const Image& pixels) const {
    SparseLayer layer{pixels.width, pixels.height, {}};
    const auto columns = static_cast<std::uint32_t>(samples_->width), unsigned_count = static_cast<std::uint32_t>(count);
    std::vector<std::uint32_t> touched;  // the pixels with a sample of their own in this layer
    touched.reserve(differs_.size());
    for (const auto& [sample, colour] : differs_)
        touched.push_back(sample / columns * static_cast<std::uint32_t>(pixels.width) + sample % columns / unsigned_count);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::uint32_t pixel : touched) {
        const std::uint32_t row = pixel / static_cast<std::uint32_t>(pixels.width), x = pixel % static_cast<std::uint32_t>(pixels.width);
        Rgba mean;
        for (int c = 0; c < 4; ++c) {
            int sum = 0;
            for (std::uint32_t s = 0; s < unsigned_count; ++s) sum += at(row * columns + x * unsigned_count + s)[c];
            mean[c] = static_cast<std::uint8_t>(std::nearbyint(static_cast<double>(sum) / count));
        }
        if (!std::equal(mean.begin(), mean.end(), pixels.rgba.begin() + static_cast<std::ptrdiff_t>(pixel) * 4))
            layer.entries.push_back({pixel, mean});
    }
    return layer;
}

}  // namespace phonglab
