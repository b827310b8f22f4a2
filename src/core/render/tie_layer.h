// One layer of the reference's other outcomes over its sample image, kept as its differences from
// that image (sparse_layer.h says why): at a sample the layer's colour is its own where it has one,
// else the image's. Whoever writes the image calls hold() before and settle() after, so that the
// layer keeps the colour it showed there, exactly as a full copy of the image would.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "phonglab/core/image/sparse_layer.h"

namespace phonglab {

class TieLayer {
public:
    // `samples` outlives the layer and keeps its size.
    explicit TieLayer(const Image& samples) : samples_(&samples) {}

    Rgba at(std::uint32_t sample) const {
        auto found = differs_.find(sample);
        return found != differs_.end() ? found->second : image_at(sample);
    }
    void set(std::uint32_t sample, const Rgba& colour) {
        if (colour == image_at(sample)) differs_.erase(sample);
        else differs_[sample] = colour;
    }
    void forget(std::uint32_t sample) { differs_.erase(sample); }  // the image's colour there
    void hold(std::uint32_t sample) { differs_.try_emplace(sample, image_at(sample)); }
    void settle(std::uint32_t sample) {
        auto found = differs_.find(sample);
        if (found != differs_.end() && found->second == image_at(sample)) differs_.erase(found);
    }

    // The layer resolved to pixels of `count` samples each (the multisample resolve of
    // framebuffer.cpp), as its differences from `pixels`, the image resolved the same way.
    SparseLayer resolved(int count, const Image& pixels) const;

private:
    Rgba image_at(std::uint32_t sample) const;

    const Image* samples_;
    std::unordered_map<std::uint32_t, Rgba> differs_;
};

}  // namespace phonglab
