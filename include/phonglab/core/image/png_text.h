// PNG text chunks (tEXt) and private chunks: phonglab's records and extra layers inside its PNGs,
// which stb_image skips when it reads them.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// The PNG with a tEXt chunk `keyword` = `text` inserted before its IEND chunk. Throws
// std::invalid_argument for bytes that are not a PNG ending with its IEND chunk.
std::string add_png_text(std::string png, std::string_view keyword, std::string_view text);

// The PNG with a chunk of `type` (4 letters; an ancillary one: lowercase first) holding `data`
// inserted before its IEND chunk. Throws std::invalid_argument as add_png_text does.
std::string add_png_chunk(std::string png, std::string_view type, std::string_view data);

// The data of every chunk of `type`, in file order (views into `png`). Throws as find_png_text does.
std::vector<std::string_view> find_png_chunks(std::string_view png, std::string_view type, const std::string& name);

// The text of the first tEXt chunk `keyword`, or nullopt where there is none. Throws
// std::invalid_argument, naming `name`, for bytes that are not a PNG, a chunk that runs past the end,
// a file that ends before its IEND chunk, or a damaged record (CRC mismatch).
std::optional<std::string> find_png_text(std::string_view png, std::string_view keyword,
                                         const std::string& name);

// The file's bytes; throws std::runtime_error naming the path where it cannot be read.
std::string read_file_bytes(const std::string& path);

}  // namespace phonglab
