// 8-bit RGBA images, top row first, and their PNG form (stb_image_write / stb_image).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// Alpha is coverage: 255 where the object or an overlay was drawn, 0 where only the background is.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width·height·4 bytes, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

    std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
    const std::uint8_t* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
    bool operator==(const Image&) const = default;
};

std::string encode_png(const Image& image);

// Atomic (write_file_atomically); throws std::runtime_error naming the path on failure.
void save_png(const std::filesystem::path& path, const Image& image);

// The same from the file's bytes, errors naming `name`.
Image decode_png(std::string_view png, const std::string& name);

// Any PNG stb_image reads, converted to RGBA; throws std::runtime_error naming the path.
Image load_png(const std::filesystem::path& path);

}  // namespace phonglab
