// The ties file: stb's PNG of the other outcomes with one tEXt chunk added before IEND, and that
// chunk read back by walking the PNG's chunks (stb_image skips text chunks).
#include "phonglab/core/image_compare_ties.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "phonglab/core/atomic_file.h"

namespace phonglab {
namespace {

constexpr std::string_view kKeyword = "phonglab-ties";
constexpr std::string_view kSignature = "\x89PNG\r\n\x1a\n";

std::uint32_t crc32(std::string_view bytes) {  // PNG's CRC (ISO 3309), bit by bit: files are small
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

void append_u32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xffu);
}
std::uint32_t read_u32(std::string_view bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
}

std::string record_text(const Image& image, std::size_t marked) {
    char text[128];
    std::snprintf(text, sizeof text, "of=%dx%d fnv1a64=%016" PRIx64 " marked=%zu", image.width, image.height,
                  image_fingerprint(image), marked);
    return text;
}

// The record's text, or what is wrong with the PNG.
std::string find_record(std::string_view png, const std::string& name) {
    if (png.substr(0, kSignature.size()) != kSignature) throw TiesError(name + ": not a PNG file");
    std::size_t at = kSignature.size();
    while (at + 12 <= png.size()) {
        std::uint32_t length = read_u32(png, at);
        if (length > png.size() - at - 12)
            throw TiesError(name + ": a PNG chunk runs past the end of the file");
        std::string_view type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
        if (type == "tEXt" && data.substr(0, kKeyword.size() + 1) == std::string(kKeyword) + '\0') {
            if (crc32(png.substr(at + 4, 4 + length)) != read_u32(png, at + 8 + length))
                throw TiesError(name + ": its ties record is damaged (CRC mismatch)");
            return std::string(data.substr(kKeyword.size() + 1));
        }
        if (type == "IEND") break;
        at += 12 + length;
    }
    throw TiesError(name +
                    ": not a ties file (no \"phonglab-ties\" record); `phonglab render --backend reference "
                    "-o OUT.png` writes the ties of OUT.png as OUT.ties.png");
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

std::string encode_ties_png(const Image& image, const Image& other) {
    std::string text = record_text(image, count_ties(image, other));
    std::string png = encode_png(other);
    std::string chunk;
    append_u32(chunk, static_cast<std::uint32_t>(kKeyword.size() + 1 + text.size()));
    chunk += "tEXt";
    chunk += kKeyword;
    chunk += '\0';
    chunk += text;
    append_u32(chunk, crc32(std::string_view(chunk).substr(4)));
    png.insert(png.size() - 12, chunk);  // stb's PNG ends with the 12-byte IEND chunk
    return png;
}

void save_ties_png(const std::filesystem::path& path, const Image& image, const Image& other) {
    write_file_atomically(path, encode_ties_png(image, other));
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
        throw TiesError(name + ": its ties record \"" + text + "\" is not of=WxH fnv1a64=HEX marked=N");
    ties.fingerprint = fingerprint;
    ties.marked = marked;
    return ties;
}

TiesFile load_ties_png(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw TiesError(path.string() + ": cannot open: " + std::strerror(errno));
    std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    TiesFile ties = decode_ties_png(bytes, path.string());
    try {
        ties.other = load_png(path);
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
    if (ties.other.width != image.width || ties.other.height != image.height)
        return fail("its pixels are " + std::to_string(ties.other.width) + "x" +
                    std::to_string(ties.other.height) + ", the image " + size);
    if (ties.fingerprint != image_fingerprint(image))
        return fail(
            "it records another image's fingerprint (the image was rendered again, or is another one)");
    std::size_t differing = count_ties(image, ties.other);
    if (differing != ties.marked)
        return fail("it records " + std::to_string(ties.marked) + " ties but differs from the image at " +
                    std::to_string(differing) + " pixels (edited)");
    return true;
}

}  // namespace phonglab
