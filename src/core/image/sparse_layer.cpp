// Sparse layers: entries kept sorted by pixel index, so that merging and densifying are single passes.
#include "phonglab/core/image/sparse_layer.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace phonglab {
namespace {

void require_size(int width, int height, const Image& image, const char* what) {
    if (width != image.width || height != image.height ||
        image.rgba.size() != static_cast<std::size_t>(width) * height * 4)
        throw std::invalid_argument(std::string(what) + ": the layer and the image differ in size");
}

Rgba pixel_at(const Image& image, std::size_t index) {
    Rgba colour;
    std::copy_n(image.rgba.begin() + static_cast<std::ptrdiff_t>(index * 4), 4, colour.begin());
    return colour;
}

}  // namespace

SparseLayer sparse_layer(const Image& image, const Image& layer) {
    require_size(image.width, image.height, layer, "sparse_layer");
    SparseLayer sparse{image.width, image.height, {}};
    const std::size_t pixels = image.rgba.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i)
        if (Rgba colour = pixel_at(layer, i); colour != pixel_at(image, i))
            sparse.entries.push_back({static_cast<std::uint32_t>(i), colour});
    return sparse;
}

Image dense_layer(const SparseLayer& layer, const Image& image) {
    require_size(layer.width, layer.height, image, "dense_layer");
    Image dense = image;
    for (const SparseLayer::Entry& entry : layer.entries)
        std::copy(entry.colour.begin(), entry.colour.end(), dense.rgba.begin() + static_cast<std::ptrdiff_t>(entry.index) * 4);
    return dense;
}

SparseLayer rebased(const SparseLayer& layer, const Image& from, const Image& to) {
    require_size(layer.width, layer.height, from, "rebased");
    require_size(layer.width, layer.height, to, "rebased");
    SparseLayer out{layer.width, layer.height, {}};
    auto entry = layer.entries.begin();
    const std::size_t pixels = to.rgba.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i) {
        bool listed = entry != layer.entries.end() && entry->index == i;
        if (!listed && std::equal(from.rgba.begin() + i * 4, from.rgba.begin() + i * 4 + 4, to.rgba.begin() + i * 4))
            continue;
        Rgba colour = listed ? (entry++)->colour : pixel_at(from, i);
        if (colour != pixel_at(to, i)) out.entries.push_back({static_cast<std::uint32_t>(i), colour});
    }
    return out;
}

Rgba layer_pixel(const SparseLayer& layer, const Image& image, int x, int y) {
    const auto index = static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(layer.width) + static_cast<std::uint32_t>(x);
    auto entry = std::lower_bound(layer.entries.begin(), layer.entries.end(), index,
                                  [](const SparseLayer::Entry& e, std::uint32_t i) { return e.index < i; });
    return entry != layer.entries.end() && entry->index == index ? entry->colour : pixel_at(image, index);
}

std::size_t count_marked(const std::vector<SparseLayer>& layers) {
    std::vector<std::uint32_t> marked;
    for (const SparseLayer& layer : layers) {
        std::vector<std::uint32_t> indices(layer.entries.size()), merged;
        std::transform(layer.entries.begin(), layer.entries.end(), indices.begin(),
                       [](const SparseLayer::Entry& e) { return e.index; });
        std::set_union(marked.begin(), marked.end(), indices.begin(), indices.end(), std::back_inserter(merged));
        marked = std::move(merged);
    }
    return marked.size();
}

}  // namespace phonglab
