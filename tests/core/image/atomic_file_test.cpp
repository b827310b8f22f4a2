// write_file_atomically: new files, replaced files, and failures that leave the old file and the
// directory as they were.
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include <sys/stat.h>

#include "catch_compat.h"

#include "phonglab/core/image/atomic_file.h"
#include "test_files.h"

using phonglab::write_file_atomically;
using phonglab::test::FileSizeLimit;
using phonglab::test::read_bytes;
using phonglab::test::TempDir;
using phonglab::test::write_bytes;

namespace {

std::string all_byte_values() {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    return bytes + bytes;  // NUL and bytes ≥ 0x80 included: nothing may treat the data as text
}

mode_t permissions(const std::filesystem::path& path) {
    struct stat info {};
    REQUIRE(::stat(path.c_str(), &info) == 0);
    return info.st_mode & 07777;
}

}  // namespace

TEST_CASE("write_file_atomically writes a new file with exactly the bytes", "[atomic]") {
    TempDir dir;
    const std::string bytes = all_byte_values();
    write_file_atomically(dir / "new.bin", bytes);
    CHECK(read_bytes(dir / "new.bin") == bytes);
    CHECK(permissions(dir / "new.bin") == 0644);  // not mkstemp's 0600
    CHECK(dir.names() == std::set<std::string>{"new.bin"});
}

TEST_CASE("write_file_atomically writes an empty file", "[atomic]") {
    TempDir dir;
    write_file_atomically(dir / "empty", "");
    CHECK(std::filesystem::is_regular_file(dir / "empty"));
    CHECK(std::filesystem::file_size(dir / "empty") == 0);
}

TEST_CASE("write_file_atomically replaces an existing file and keeps its permissions", "[atomic]") {
    TempDir dir;
    write_bytes(dir / "file", "the old contents, longer than the new ones");
    REQUIRE(::chmod((dir / "file").c_str(), 0600) == 0);
    write_file_atomically(dir / "file", "new");
    CHECK(read_bytes(dir / "file") == "new");
    CHECK(permissions(dir / "file") == 0600);
    CHECK(dir.names() == std::set<std::string>{"file"});
}

TEST_CASE("a write that fails midway keeps the old bytes and leaves no temporary file", "[atomic]") {
    TempDir dir;
    const std::string old_bytes = "old bytes";
    write_bytes(dir / "file", old_bytes);
    std::string message;
    {
        FileSizeLimit limit(16);  // the temporary file can hold 16 bytes, then write() fails with EFBIG
        try {
            write_file_atomically(dir / "file", std::string(4096, 'x'));
        } catch (const std::runtime_error& error) {
            message = error.what();
        }
    }
    INFO(message);
    CHECK(message.find((dir / "file").string()) != std::string::npos);
    CHECK(message.find("write") != std::string::npos);
    CHECK(read_bytes(dir / "file") == old_bytes);
    CHECK(dir.names() == std::set<std::string>{"file"});
}

TEST_CASE("replacing a directory fails, and the directory and its parent stay as they were", "[atomic]") {
    TempDir dir;
    std::filesystem::create_directory(dir / "target");
    write_bytes(dir / "target" / "inside", "kept");
    CHECK_THROWS_WITH(write_file_atomically(dir / "target", "bytes"),
                      Catch::Matchers::ContainsSubstring((dir / "target").string()) && Catch::Matchers::ContainsSubstring("replace"));
    CHECK(std::filesystem::is_directory(dir / "target"));
    CHECK(read_bytes(dir / "target" / "inside") == "kept");
    CHECK(dir.names() == std::set<std::string>{"target"});
}

TEST_CASE("a path under a regular file fails naming the path", "[atomic]") {
    TempDir dir;
    write_bytes(dir / "plain", "not a directory");
    const std::filesystem::path path = dir / "plain" / "file";
    CHECK_THROWS_WITH(write_file_atomically(path, "bytes"), Catch::Matchers::ContainsSubstring(path.string()));
    CHECK(read_bytes(dir / "plain") == "not a directory");
    CHECK(dir.names() == std::set<std::string>{"plain"});
}
