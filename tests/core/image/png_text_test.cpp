// PNG text chunks: the bytes add_png_text writes, checked against a chunk laid out by hand, the
// record found again in a PNG that stb wrote, and each damaged file find_png_text names in its error.
#include "catch_compat.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/png_text.h"

using namespace phonglab;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Message;

namespace {

using namespace std::string_literals;  // "…"s keeps the NUL bytes inside the literals

const std::string kSignature = "\x89PNG\r\n\x1a\n"s;
// The 12-byte IEND chunk every PNG ends with: length 0, the type, and the CRC of "IEND".
const std::string kIend = "\0\0\0\0IEND\xae\x42\x60\x82"s;
// A tEXt chunk "key" = "value" laid out by hand: the data's length 9, the type, the data, and the
// CRC-32 of the type and data (0x04be0284, as zlib's crc32 computes it for "tEXtkey\0value").
const std::string kKeyValueChunk = "\0\0\0\x09tEXtkey\0value\x04\xbe\x02\x84"s;

}  // namespace

TEST_CASE("add_png_text writes the chunk laid out by hand just before IEND", "[png_text]") {
    // A wrong length, a CRC over the wrong bytes or the chunk put after IEND changes these bytes.
    CHECK(add_png_text(kSignature + kIend, "key", "value") == kSignature + kKeyValueChunk + kIend);
}

TEST_CASE("add_png_text refuses bytes that do not end with IEND", "[png_text]") {
    for (const std::string& bad : {""s, "short"s, kSignature, kSignature + kKeyValueChunk, kIend})
        CHECK_THROWS_MATCHES(add_png_text(bad, "key", "value"), std::invalid_argument,
                             Message("add_png_text: the bytes are not a PNG that ends with its IEND chunk"));
}

TEST_CASE("find_png_text reads a hand-made chunk and tells keywords apart", "[png_text]") {
    const std::string png = kSignature + kKeyValueChunk + kIend;
    CHECK(find_png_text(png, "key", "hand.png") == std::optional<std::string>("value"));
    // The keyword must match whole: "ke" is a prefix of "key" but not the chunk's keyword.
    CHECK_FALSE(find_png_text(png, "ke", "hand.png"));
    CHECK_FALSE(find_png_text(png, "keys", "hand.png"));
    CHECK_FALSE(find_png_text(kSignature + kIend, "key", "hand.png"));  // no tEXt chunk at all
}

TEST_CASE("png text records survive in a PNG that stb wrote and the first of two is found", "[png_text]") {
    const std::string plain = encode_png(Image(3, 2));
    CHECK_FALSE(find_png_text(plain, "phonglab", "plain.png"));

    std::string png = add_png_text(plain, "phonglab", "first record");
    png = add_png_text(png, "other", "");
    png = add_png_text(png, "phonglab", "second record");
    CHECK(find_png_text(png, "phonglab", "x.png") == std::optional<std::string>("first record"));
    CHECK(find_png_text(png, "other", "x.png") == std::optional<std::string>(""));  // an empty text is a text
    // The image itself reads back unchanged: stb skips the chunks it does not know.
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "phonglab_png_text_test.png";
    {
        std::ofstream out(path, std::ios::binary);
        out << png;
    }
    Image read = load_png(path);
    std::filesystem::remove(path);
    CHECK(read == Image(3, 2));
}

TEST_CASE("find_png_text names the file for bytes that are not a PNG or a damaged chunk", "[png_text]") {
    SECTION("not a PNG: the signature is missing") {
        CHECK_THROWS_MATCHES(find_png_text("GIF89a and more", "key", "pic.gif"), std::invalid_argument,
                             Message("pic.gif: not a PNG file"));
        CHECK_THROWS_MATCHES(find_png_text("", "key", "empty.png"), std::invalid_argument,
                             Message("empty.png: not a PNG file"));
    }
    SECTION("a chunk whose length runs past the end of the file") {
        // The hand-made file cut one byte short, inside its tEXt chunk's CRC: the length 9 no longer fits.
        const std::string cut = kSignature + kKeyValueChunk.substr(0, kKeyValueChunk.size() - 1);
        CHECK_THROWS_MATCHES(find_png_text(cut, "key", "cut.png"), std::invalid_argument,
                             Message("cut.png: a PNG chunk runs past the end of the file"));
    }
    SECTION("a file cut short between its chunks, before IEND") {
        for (std::size_t cut : {0, 1, 11}) {  // no IEND at all, or fewer than a chunk's 12 bytes of it
            const std::string png = kSignature + kKeyValueChunk + kIend.substr(0, cut);
            CHECK_THROWS_MATCHES(find_png_text(png, "other", "cut.png"), std::invalid_argument,
                                 Message("cut.png: the file ends before its IEND chunk (cut short?)"));
        }
        // The record asked for comes before the cut: it is found.
        CHECK(find_png_text(kSignature + kKeyValueChunk, "key", "cut.png") ==
              std::optional<std::string>("value"));
    }
    SECTION("a record whose bytes no longer match its CRC") {
        std::string png = kSignature + kKeyValueChunk + kIend;
        png[kSignature.size() + 8 + 4] = 'V';  // "value" becomes "Value"
        CHECK_THROWS_MATCHES(find_png_text(png, "key", "bad.png"), std::invalid_argument,
                             Message("bad.png: its key record is damaged (CRC mismatch)"));
        // Only the record asked for is checked: another keyword's search passes it by.
        CHECK_FALSE(find_png_text(png, "other", "bad.png"));
    }
}

TEST_CASE("read_file_bytes returns every byte and names a file it cannot open", "[png_text]") {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "phonglab_png_text_test.bin";
    const std::string bytes = "a\0b\r\n\x89\xff"s;  // a NUL, a CR LF and high bytes: read as binary, whole
    {
        std::ofstream out(path, std::ios::binary);
        out << bytes;
    }
    CHECK(read_file_bytes(path.string()) == bytes);
    std::filesystem::remove(path);
    CHECK_THROWS_MATCHES(read_file_bytes(path.string()), std::runtime_error,
                         Message(path.string() + ": cannot open: No such file or directory"));
}
