// PNG encode, atomic save and load through stb, with the checks stb leaves to its caller.
#include "phonglab/core/image/image.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>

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
    int width = 0, height = 0, channels = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 4),
                                                   stbi_image_free);
    if (!data) throw std::runtime_error(path.string() + ": cannot read as PNG: " + failure_reason());
    Image image(width, height);
    std::copy_n(data.get(), image.rgba.size(), image.rgba.begin());
    return image;
}

}  // namespace phonglab
