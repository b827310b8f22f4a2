// The ties file: stb's PNG of the other outcomes with one tEXt chunk added before IEND, and that
// chunk read back by walking the PNG's chunks (stb_image skips text chunks).
#include "phonglab/core/image/image_compare_ties.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/image/png_text.h"

namespace phonglab {
namespace {

constexpr std::string_view kKeyword = "phonglab-ties";
constexpr std::string_view kLevelKeyword = "phonglab-level";
// The chunk of each layer after the first (ancillary, private, unsafe to copy: it belongs to the pixels).
constexpr std::string_view kLayerChunk = "phLA";
constexpr std::string_view kChunksLayout = " layout=chunks";
std::string record_text(const Image& image, std::size_t marked) {
    char text[128];
    std::snprintf(text, sizeof text, "of=%dx%d fnv1a64=%016" PRIx64 " marked=%zu", image.width, image.height,
                  image_fingerprint(image), marked);
    return text;
}

// A record's text as a refusal quotes it: its control characters (C0, DEL, C1 in UTF-8) as \xNN, so
// that a file cannot send a terminal an escape sequence through the message.
std::string shown(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        auto byte = static_cast<unsigned char>(text[i]);
        bool c1 = byte == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                  static_cast<unsigned char>(text[i + 1]) <= 0x9f;
        if (byte >= 0x20 && byte != 0x7f && !c1) {
            out += text[i];
            continue;
        }
        char escaped[5];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        out += escaped;
    }
    return out;
}

// find_png_text, its errors as TiesError.
std::optional<std::string> find_text(std::string_view png, std::string_view keyword, const std::string& name) {
    try {
        return find_png_text(png, keyword, name);
    } catch (const std::invalid_argument& error) {
        throw TiesError(error.what());
    }
}

// The record's text, or what is wrong with the PNG.
std::string find_record(std::string_view png, const std::string& name) {
    if (std::optional<std::string> text = find_text(png, kKeyword, name)) return *text;
    throw TiesError(name +
                    ": not a ties file (no \"phonglab-ties\" record); `phonglab render --backend reference "
                    "-o OUT.png` writes the ties of OUT.png as OUT.ties.png");
}

// A file's pixels as its layers, the first on top.
std::vector<Image> split_layers(const Image& all, int count, const std::string& name) {
    if (all.height % count != 0)
        throw TiesError(name + ": its " + std::to_string(count) + " layers are not of one height");
    std::vector<Image> layers(static_cast<std::size_t>(count), Image(all.width, all.height / count));
    auto size = static_cast<std::ptrdiff_t>(layers.front().rgba.size());
    for (int k = 0; k < count; ++k)
        std::copy_n(all.rgba.begin() + k * size, size, layers[static_cast<std::size_t>(k)].rgba.begin());
    return layers;
}

}  // namespace

std::uint64_t image_fingerprint(const Image& image) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    auto mix = [&hash](std::uint8_t byte) {
        hash ^= byte;
        hash *= 0x100000001b3ull;
    };
    for (int v : {image.width, image.height})
        for (int shift = 0; shift < 32; shift += 8)
            mix(static_cast<std::uint8_t>((static_cast<unsigned>(v) >> shift) & 0xffu));
    for (std::uint8_t byte : image.rgba) mix(byte);
    return hash;
}

std::size_t count_ties(const Image& image, const Image& other) {
    if (image.width != other.width || image.height != other.height || image.rgba.size() != other.rgba.size())
        throw std::invalid_argument("count_ties: the images differ in size");
    std::size_t ties = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        if (!std::equal(image.rgba.begin() + i, image.rgba.begin() + i + 4, other.rgba.begin() + i)) ++ties;
    return ties;
}

std::size_t count_ties(const Image& image, const std::vector<Image>& layers) {
    for (const Image& layer : layers)
        if (layer.width != image.width || layer.height != image.height || layer.rgba.size() != image.rgba.size())
            throw std::invalid_argument("count_ties: the images differ in size");
    std::size_t ties = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        ties += std::any_of(layers.begin(), layers.end(), [&](const Image& layer) {
            return !std::equal(image.rgba.begin() + i, image.rgba.begin() + i + 4, layer.rgba.begin() + i);
        });
    return ties;
}

std::string encode_sparse_conformant_ties_png(const Image& image, const std::vector<SparseLayer>& layers, int subpixel_bits) {
    if (layers.empty() || layers.size() > static_cast<std::size_t>(kMaxTieLayers))
        throw std::invalid_argument("encode_conformant_ties_png: 1 to " + std::to_string(kMaxTieLayers) + " layers");
    // Each layer whole only while it is encoded: one at a time beside the image.
    std::string png = encode_png(dense_layer(layers.front(), image));  // throws where the sizes differ
    for (std::size_t k = 1; k < layers.size(); ++k)
        png = add_png_chunk(std::move(png), kLayerChunk, encode_png(dense_layer(layers[k], image)));
    png = add_png_text(std::move(png), kKeyword, record_text(image, count_marked(layers)));
    return add_png_text(std::move(png), kLevelKeyword,
                        "conformant subpixel-bits=" + std::to_string(subpixel_bits) +
                            " layers=" + std::to_string(layers.size()) + std::string(kChunksLayout));
}

std::string encode_conformant_ties_png(const Image& image, const std::vector<Image>& layers, int subpixel_bits) {
    std::vector<SparseLayer> sparse;
    for (const Image& layer : layers) sparse.push_back(sparse_layer(image, layer));  // throws where the sizes differ
    return encode_sparse_conformant_ties_png(image, sparse, subpixel_bits);
}

void save_conformant_ties_png(const std::filesystem::path& path, const Image& image,
                              const std::vector<Image>& layers, int subpixel_bits) {
    write_file_atomically(path, encode_conformant_ties_png(image, layers, subpixel_bits));
}

std::string encode_ties_png(const Image& image, const Image& other, std::optional<int> conformant_subpixel_bits) {
    std::string text = record_text(image, count_ties(image, other));
    std::string png = add_png_text(encode_png(other), kKeyword, text);
    if (conformant_subpixel_bits)
        png = add_png_text(std::move(png), kLevelKeyword,
                           "conformant subpixel-bits=" + std::to_string(*conformant_subpixel_bits));
    return png;
}

std::string encode_ties_png(const Image& image, const SparseLayer& other) {
    return encode_ties_png(image, dense_layer(other, image));
}

void save_ties_png(const std::filesystem::path& path, const Image& image, const Image& other,
                   std::optional<int> conformant_subpixel_bits) {
    write_file_atomically(path, encode_ties_png(image, other, conformant_subpixel_bits));
}

TiesFile decode_ties_png(std::string_view png, const std::string& name) {
    std::string text = find_record(png, name);
    TiesFile ties;
    std::uint64_t fingerprint = 0;
    std::size_t marked = 0;
    int consumed = 0;
    if (std::sscanf(text.c_str(), "of=%dx%d fnv1a64=%16" SCNx64 " marked=%zu%n", &ties.width, &ties.height,
                    &fingerprint, &marked, &consumed) != 4 ||
        static_cast<std::size_t>(consumed) != text.size() || ties.width < 1 || ties.height < 1)
        throw TiesError(name + ": its ties record \"" + shown(text) + "\" is not of=WxH fnv1a64=HEX marked=N");
    ties.fingerprint = fingerprint;
    ties.marked = marked;
    if (std::optional<std::string> level = find_text(png, kLevelKeyword, name)) {
        int bits = 0, layers = 1;
        consumed = 0;
        std::string_view record = *level;
        ties.layers_in_chunks = record.size() >= kChunksLayout.size() && record.substr(record.size() - kChunksLayout.size()) == kChunksLayout;
        std::string fields_text(record.substr(0, record.size() - (ties.layers_in_chunks ? kChunksLayout.size() : 0)));
        int fields = std::sscanf(fields_text.c_str(), "conformant subpixel-bits=%d layers=%d%n", &bits, &layers, &consumed);
        if (fields == 1) std::sscanf(fields_text.c_str(), "conformant subpixel-bits=%d%n", &bits, &consumed);
        if (fields < 1 || static_cast<std::size_t>(consumed) != fields_text.size() || bits < 4 || layers < 1 ||
            layers > kMaxTieLayers || (ties.layers_in_chunks && fields != 2))
            throw TiesError(name + ": its level record \"" + shown(*level) + "\" is not conformant subpixel-bits=N [layers=1.." +
                            std::to_string(kMaxTieLayers) + " [layout=chunks]]");
        ties.conformant_subpixel_bits = bits;
        ties.layer_count = layers;
    }
    return ties;
}

TiesFile load_ties_png(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw TiesError(path.string() + ": cannot open: " + std::strerror(errno));
    std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    TiesFile ties = decode_ties_png(bytes, path.string());
    try {
        if (!ties.layers_in_chunks) {
            ties.layers = split_layers(decode_png(bytes, path.string()), ties.layer_count, path.string());
            return ties;
        }
        ties.layers.push_back(decode_png(bytes, path.string()));
        std::vector<std::string_view> chunks = find_png_chunks(bytes, kLayerChunk, path.string());
        if (chunks.size() + 1 != static_cast<std::size_t>(ties.layer_count))
            throw TiesError(path.string() + ": it records " + std::to_string(ties.layer_count) + " layers but holds " +
                            std::to_string(chunks.size() + 1));
        for (std::string_view chunk : chunks) ties.layers.push_back(decode_png(chunk, path.string() + ": a layer"));
    } catch (const TiesError&) {
        throw;
    } catch (const std::exception& error) {
        throw TiesError(error.what());
    }
    return ties;
}

bool ties_belong_to(const TiesFile& ties, const Image& image, std::string* why) {
    auto fail = [why](std::string reason) {
        if (why) *why = std::move(reason);
        return false;
    };
    std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
    if (ties.width != image.width || ties.height != image.height)
        return fail("it records a " + std::to_string(ties.width) + "x" + std::to_string(ties.height) +
                    " image, this one is " + size);
    if (ties.layers.empty()) return fail("it holds no pixels");
    for (const Image& layer : ties.layers)
        if (layer.width != image.width || layer.height != image.height)
            return fail("its pixels are " + std::to_string(layer.width) + "x" + std::to_string(layer.height) +
                        (ties.layers.size() > 1 ? " a layer" : "") + ", the image " + size);
    if (ties.fingerprint != image_fingerprint(image))
        return fail(
            "it records another image's fingerprint (the image was rendered again, or is another one)");
    std::size_t differing = count_ties(image, ties.layers);
    if (differing != ties.marked)
        return fail("it records " + std::to_string(ties.marked) + " ties but differs from the image at " +
                    std::to_string(differing) + " pixels (edited)");
    return true;
}

}  // namespace phonglab
