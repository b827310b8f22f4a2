// PNG encode, save and load: lossless round trips with alpha, and errors that name the file.
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include "catch_compat.h"

#include "phonglab/core/image/image.h"
#include "test_files.h"

using phonglab::encode_png;
using phonglab::Image;
using phonglab::load_png;
using phonglab::save_png;
using phonglab::test::read_bytes;
using phonglab::test::TempDir;
using phonglab::test::write_bytes;

namespace {

// Every channel random, alpha included, so that any channel mix-up or premultiplication shows.
Image random_image(int width, int height, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    Image image(width, height);
    for (std::uint8_t& channel : image.rgba) channel = static_cast<std::uint8_t>(byte(random));
    return image;
}

}  // namespace

TEST_CASE("PNG save and load give back every byte, at odd and even sizes", "[image]") {
    TempDir dir;
    for (auto [width, height] : {std::pair{1, 1}, std::pair{3, 7}, std::pair{64, 48}, std::pair{257, 2}}) {
        CAPTURE(width, height);
        const Image image = random_image(width, height, static_cast<std::uint32_t>(width * 1000 + height));
        save_png(dir / "image.png", image);
        CHECK(load_png(dir / "image.png") == image);
    }
}

TEST_CASE("PNG keeps the colour under zero alpha and every alpha level", "[image]") {
    Image image(256, 1);
    for (int x = 0; x < 256; ++x) {
        std::uint8_t* p = image.pixel(x, 0);
        p[0] = 10;
        p[1] = 200;
        p[2] = static_cast<std::uint8_t>(255 - x);
        p[3] = static_cast<std::uint8_t>(x);  // alpha 0 (background) … 255 (covered)
    }
    TempDir dir;
    save_png(dir / "alpha.png", image);
    CHECK(load_png(dir / "alpha.png") == image);
}

TEST_CASE("the first row written is the top row of the PNG", "[image]") {
    Image image(1, 2);
    image.pixel(0, 0)[0] = 255;  // top: red
    image.pixel(0, 0)[3] = 255;
    image.pixel(0, 1)[2] = 255;  // bottom: blue
    image.pixel(0, 1)[3] = 255;
    TempDir dir;
    save_png(dir / "rows.png", image);
    Image loaded = load_png(dir / "rows.png");
    CHECK(loaded.pixel(0, 0)[0] == 255);
    CHECK(loaded.pixel(0, 1)[2] == 255);
}

TEST_CASE("encode_png gives a PNG file's bytes, as save_png writes them", "[image]") {
    const Image image = random_image(5, 4, 7);
    const std::string png = encode_png(image);
    CHECK(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    TempDir dir;
    save_png(dir / "image.png", image);
    CHECK(read_bytes(dir / "image.png") == png);
}

TEST_CASE("encode_png refuses an empty image and one whose pixels are not all there", "[image]") {
    CHECK_THROWS_AS(encode_png(Image()), std::runtime_error);
    Image short_of_pixels(4, 4);
    short_of_pixels.rgba.resize(4 * 4 * 4 - 1);  // stb would read one byte past the end
    CHECK_THROWS_WITH(encode_png(short_of_pixels), Catch::Matchers::ContainsSubstring("4x4"));
}

TEST_CASE("loading a file that is not a PNG, or no file, throws naming the path", "[image]") {
    TempDir dir;
    write_bytes(dir / "not.png", "this is text, not a PNG");
    CHECK_THROWS_WITH(load_png(dir / "not.png"), Catch::Matchers::ContainsSubstring((dir / "not.png").string()));
    // stb's own reason: its text is no PNG's chunks, so no chunk of it is called truncated.
    CHECK_THROWS_WITH(load_png(dir / "not.png"), Catch::Matchers::EndsWith("cannot read as PNG: unknown image type"));
    CHECK_THROWS_WITH(load_png(dir / "missing.png"), Catch::Matchers::ContainsSubstring((dir / "missing.png").string()));
    const std::string truncated = encode_png(random_image(8, 8, 3)).substr(0, 40);
    write_bytes(dir / "truncated.png", truncated);
    CHECK_THROWS_WITH(load_png(dir / "truncated.png"), Catch::Matchers::ContainsSubstring((dir / "truncated.png").string()));
    // Cut inside the image data, with its chunk's header whole: refused before stb allocates for it.
    write_bytes(dir / "cut.png", encode_png(random_image(8, 8, 3)).substr(0, 50));
    CHECK_THROWS_WITH(load_png(dir / "cut.png"), Catch::Matchers::ContainsSubstring("truncated: the chunk at byte 33"));
}
