// Writing a file so that a crash or a failure leaves either the old file or the new one, never a torn one.
#pragma once

#include <filesystem>
#include <string_view>

namespace phonglab {

// Writes `bytes` to a temporary file beside `path`, flushes it, and renames it over `path`.
// Throws std::runtime_error naming the path and the reason; the old file and the directory are
// then as they were (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace phonglab
