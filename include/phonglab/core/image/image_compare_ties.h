// A reference render's ties as a file beside its image: the other outcome at each tie, bound by
// a fingerprint to the one image it belongs to, so that it cannot vouch for any other image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/sparse_layer.h"

namespace phonglab {

// FNV-1a (64 bits) over the width, the height and the RGBA bytes.
std::uint64_t image_fingerprint(const Image& image);

// The pixels where `other` differs from `image`: the ties, each with its other outcome there.
std::size_t count_ties(const Image& image, const Image& other);
// Where any layer differs.
std::size_t count_ties(const Image& image, const std::vector<Image>& layers);

struct TiesFile {
    // Each tie's other outcomes, a layer each (the exact level: one); the image's own pixel everywhere
    // else.
    std::vector<Image> layers;
    int width = 0, height = 0;      // of the image it belongs to
    std::uint64_t fingerprint = 0;  // image_fingerprint of that image
    std::size_t marked = 0;         // its ties: pixels where a layer differs from that image
    // The conformant level's ties (reference_renderer.h's Conformance) for that subpixel precision,
    // recorded in a second tEXt chunk "phonglab-level"; none: the exact level's ties.
    std::optional<int> conformant_subpixel_bits;
    int layer_count = 1;  // recorded as "layers=N"
    bool layers_in_chunks = false;  // "layout=chunks": see encode_conformant_ties_png; else one above the other
};

// The conformant level's ties file, bound to `image` as the exact one is: the first layer
// (ReferenceRender::alternatives) is the PNG's own pixels, each further one a PNG of its own in a
// private chunk "phLA" after them, so that every layer of an image as large as `render` takes stays
// within what a PNG encoder and decoder take; "layers=N layout=chunks" in its level record. Files
// written before, the N layers one above the other in one PNG of N times the height (and of 1 and 2
// layers, without the snapped layer), read as such.
inline constexpr int kMaxTieLayers = 8;
std::string encode_conformant_ties_png(const Image& image, const std::vector<Image>& layers, int subpixel_bits);
std::string encode_sparse_conformant_ties_png(const Image& image, const std::vector<SparseLayer>& layers, int subpixel_bits);
void save_conformant_ties_png(const std::filesystem::path& path, const Image& image,
                              const std::vector<Image>& layers, int subpixel_bits);  // atomic

// A ties file that cannot be read, or is not one (no record), or belongs to another image.
struct TiesError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// A PNG of `other` with a tEXt chunk "phonglab-ties" that records `image`'s size, fingerprint
// and tie count. Throws std::invalid_argument when the sizes differ.
std::string encode_ties_png(const Image& image, const Image& other,
                            std::optional<int> conformant_subpixel_bits = std::nullopt);
std::string encode_ties_png(const Image& image, const SparseLayer& other);  // the exact level's
void save_ties_png(const std::filesystem::path& path, const Image& image, const Image& other,
                   std::optional<int> conformant_subpixel_bits = std::nullopt);  // atomic

// Throws TiesError naming `name` when the bytes are not a PNG with a well-formed record.
TiesFile decode_ties_png(std::string_view png, const std::string& name);
TiesFile load_ties_png(const std::filesystem::path& path);

// Whether `ties` belongs to `image`: same size, same fingerprint, and its pixels differ from the
// image at exactly the recorded number of ties. `why` says which failed.
bool ties_belong_to(const TiesFile& ties, const Image& image, std::string* why = nullptr);

}  // namespace phonglab
