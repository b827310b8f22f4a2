// tEXt and private chunks written after stb's PNG data and found again by walking the chunks (PNG 1.2,
// §4.2.3).
#include "phonglab/core/image/png_text.h"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace phonglab {
namespace {

constexpr std::string_view kSignature = "\x89PNG\r\n\x1a\n";
// The 12-byte IEND chunk every PNG ends with: length 0, the type, and the CRC of "IEND".
constexpr std::string_view kIend{"\0\0\0\0IEND\xae\x42\x60\x82", 12};

// PNG's CRC (ISO 3309) a byte at a time from a table: a layer's chunk runs to many megabytes.
std::uint32_t crc32(std::string_view bytes) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int bit = 0; bit < 8; ++bit) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) crc = table[(crc ^ byte) & 0xffu] ^ (crc >> 8);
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

void require_iend(const std::string& png, const char* who) {
    if (png.size() < kSignature.size() + kIend.size() || png.substr(0, kSignature.size()) != kSignature ||
        std::string_view(png).substr(png.size() - kIend.size()) != kIend)
        throw std::invalid_argument(std::string(who) + ": the bytes are not a PNG that ends with its IEND chunk");
}

}  // namespace

std::string add_png_text(std::string png, std::string_view keyword, std::string_view text) {
    require_iend(png, "add_png_text");
    return add_png_chunk(std::move(png), "tEXt", std::string(keyword) + '\0' + std::string(text));
}

std::string add_png_chunk(std::string png, std::string_view type, std::string_view data) {
    require_iend(png, "add_png_chunk");
    if (type.size() != 4 || data.size() > 0x7fffffffu)
        throw std::invalid_argument("add_png_chunk: a chunk type is 4 letters and its data under 2^31 bytes");
    std::string chunk;
    chunk.reserve(data.size() + 12);
    append_u32(chunk, static_cast<std::uint32_t>(data.size()));
    chunk += type;
    chunk += data;
    append_u32(chunk, crc32(std::string_view(chunk).substr(4)));
    png.insert(png.size() - kIend.size(), chunk);
    return png;
}

std::vector<std::string_view> find_png_chunks(std::string_view png, std::string_view type, const std::string& name) {
    if (png.substr(0, kSignature.size()) != kSignature) throw std::invalid_argument(name + ": not a PNG file");
    std::vector<std::string_view> found;
    for (std::size_t at = kSignature.size(); at + 12 <= png.size();) {
        std::uint32_t length = read_u32(png, at);
        if (length > png.size() - at - 12)
            throw std::invalid_argument(name + ": a PNG chunk runs past the end of the file");
        std::string_view chunk_type = png.substr(at + 4, 4);
        if (chunk_type == "IEND") return found;
        if (chunk_type == type) {
            if (crc32(png.substr(at + 4, 4 + length)) != read_u32(png, at + 8 + length))
                throw std::invalid_argument(name + ": its " + std::string(type) + " chunk is damaged (CRC mismatch)");
            found.push_back(png.substr(at + 8, length));
        }
        at += 12 + length;
    }
    throw std::invalid_argument(name + ": the file ends before its IEND chunk (cut short?)");
}

std::optional<std::string> find_png_text(std::string_view png, std::string_view keyword,
                                         const std::string& name) {
    if (png.substr(0, kSignature.size()) != kSignature)
        throw std::invalid_argument(name + ": not a PNG file");
    const std::string prefix = std::string(keyword) + '\0';
    std::size_t at = kSignature.size();
    while (at + 12 <= png.size()) {
        std::uint32_t length = read_u32(png, at);
        if (length > png.size() - at - 12)
            throw std::invalid_argument(name + ": a PNG chunk runs past the end of the file");
        std::string_view type = png.substr(at + 4, 4), data = png.substr(at + 8, length);
        if (type == "tEXt" && data.substr(0, prefix.size()) == prefix) {
            if (crc32(png.substr(at + 4, 4 + length)) != read_u32(png, at + 8 + length))
                throw std::invalid_argument(name + ": its " + std::string(keyword) +
                                            " record is damaged (CRC mismatch)");
            return std::string(data.substr(prefix.size()));
        }
        if (type == "IEND") return std::nullopt;
        at += 12 + length;
    }
    throw std::invalid_argument(name + ": the file ends before its IEND chunk (cut short?)");
}

std::string read_file_bytes(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
    return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

}  // namespace phonglab
