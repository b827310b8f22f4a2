// PNG encode, atomic save and load through stb, with the checks stb leaves to its caller.
#include "phonglab/core/image/image.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include <stb_image.h>
#include <stb_image_write.h>

#include "phonglab/core/image/atomic_file.h"

namespace phonglab {

namespace {

// stb_image_write reads width·height·4 bytes and sizes its buffers with int arithmetic, (4w + 1)·h:
// an image whose pixels are not all there, or too large for an int, would be read past its end.
bool encodable(const Image& image) {
    if (image.width <= 0 || image.height <= 0) return false;
    auto pixels = static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
    auto filtered_bytes =
        (4 * static_cast<std::uint64_t>(image.width) + 1) * static_cast<std::uint64_t>(image.height);
    return image.rgba.size() == pixels * 4 && filtered_bytes <= static_cast<std::uint64_t>(INT_MAX);
}

// stb's reason for a refusal, as a message may show it: for an unknown chunk stb writes the chunk's
// four type bytes from the file into the reason, so anything but printable ASCII is shown as \xNN.
std::string failure_reason() {
    std::string shown;
    for (const char* c = stbi_failure_reason(); c && *c; ++c) {
        auto byte = static_cast<unsigned char>(*c);
        char escaped[5];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        shown += byte >= 0x20 && byte < 0x7f ? std::string(1, *c) : std::string(escaped);
    }
    return shown;
}

// stb_image grows its buffer to an IDAT chunk's declared length before it reads the chunk, so a
// file of a few bytes whose chunk claims 2 GB has it allocate 2 GB. The chunks are walked first,
// up to IEND, `header(at)` giving the 8 bytes (length, type) at byte `at`; a chunk longer than
// what is left of the `size` bytes is refused. Empty where every chunk fits.
std::string overlong_chunk(std::uint64_t size, const std::function<std::string(std::uint64_t)>& header) {
    // Not a PNG (no signature): stb says so better than a walk over chunks that are not there.
    if (size < 8 || header(0) != std::string("\x89PNG\r\n\x1a\n", 8)) return {};
    for (std::uint64_t at = 8; at + 8 <= size;) {
        const std::string h = header(at);
        if (h.size() < 8) return {};
        std::uint64_t length = 0;
        for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(h[i]);
        if (length > size - at - 8)
            return "truncated: the chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                   " bytes, and " + std::to_string(size - at - 8) + " are left";
        if (h.compare(4, 4, "IEND") == 0) return {};
        at += 12 + length;
    }
    return {};
}

}  // namespace

std::string encode_png(const Image& image) {
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (!encodable(image) || stbi_write_png_to_func(append, &png, image.width, image.height, 4,
                                                    image.rgba.data(), image.width * 4) == 0)
        throw std::runtime_error("cannot encode a " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " image of " +
                                 std::to_string(image.rgba.size()) + " bytes as PNG");
    return png;
}

void save_png(const std::filesystem::path& path, const Image& image) {
    write_file_atomically(path, encode_png(image));
}

Image decode_png(std::string_view png, const std::string& name) {
    int width = 0, height = 0, channels = 0;
    if (png.size() > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error(name + ": cannot read as PNG: over 2 GiB");
    if (std::string why = overlong_chunk(png.size(), [&](std::uint64_t at) { return std::string(png.substr(at, 8)); });
        !why.empty())
        throw std::runtime_error(name + ": cannot read as PNG: " + why);
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), static_cast<int>(png.size()), &width,
                              &height, &channels, 4),
        stbi_image_free);
    if (!data) throw std::runtime_error(name + ": cannot read as PNG: " + failure_reason());
    Image image(width, height);
    std::copy_n(data.get(), image.rgba.size(), image.rgba.begin());
    return image;
}

Image load_png(const std::filesystem::path& path) {
    if (std::ifstream file{path, std::ios::binary}) {
        std::error_code error;
        const std::uint64_t size = std::filesystem::file_size(path, error);
        std::string why = error ? std::string() : overlong_chunk(size, [&](std::uint64_t at) {
            std::string header(8, '\0');
            file.seekg(static_cast<std::streamoff>(at));
            file.read(header.data(), 8);
            return file ? header : std::string();
        });
        if (!why.empty()) throw std::runtime_error(path.string() + ": cannot read as PNG: " + why);
    }
    int width = 0, height = 0, channels = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 4),
                                                   stbi_image_free);
    if (!data) throw std::runtime_error(path.string() + ": cannot read as PNG: " + failure_reason());
    Image image(width, height);
    std::copy_n(data.get(), image.rgba.size(), image.rgba.begin());
    return image;
}

}  // namespace phonglab
