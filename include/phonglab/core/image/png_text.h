// PNG text chunks (tEXt): phonglab's records inside its PNGs, which stb_image skips when it reads them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace phonglab {

// The PNG with a tEXt chunk `keyword` = `text` inserted before its IEND chunk. Throws
// std::invalid_argument for bytes that are not a PNG ending with its IEND chunk.
std::string add_png_text(std::string png, std::string_view keyword, std::string_view text);

// The text of the first tEXt chunk `keyword`, or nullopt where there is none. Throws
// std::invalid_argument, naming `name`, for bytes that are not a PNG, a chunk that runs past the end,
// a file that ends before its IEND chunk, or a damaged record (CRC mismatch).
std::optional<std::string> find_png_text(std::string_view png, std::string_view keyword,
                                         const std::string& name);

// The file's bytes; throws std::runtime_error naming the path where it cannot be read.
std::string read_file_bytes(const std::string& path);

}  // namespace phonglab
