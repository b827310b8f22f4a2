// The scaled heat map: each pixel's colour on the ramp worked out by hand, blue where only one image
// covers the pixel, and the legend's box, ramp and digits at the pixels the 3×5 font puts them.
#include "catch_compat.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "phonglab/core/image/heatmap.h"

using namespace phonglab;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::Message;

namespace {

std::array<int, 4> rgba(const Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

constexpr std::array<int, 4> kBlack{0, 0, 0, 255}, kRed{255, 0, 0, 255}, kYellow{255, 255, 0, 255},
    kBlue{0, 0, 255, 255}, kGrey{64, 64, 64, 255}, kWhite{255, 255, 255, 255};

void cover(Image& image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
}

}  // namespace

TEST_CASE("the heat map is black at no difference red at half the largest and yellow at it", "[heatmap]") {
    // 8×4 is too small for the legend (it needs 41×12 pixels for "…/255"), so every pixel shows the ramp.
    Image a(8, 4), b(8, 4);
    cover(a);
    cover(b);
    b.pixel(1, 0)[0] = 100;  // the largest difference, 100/255
    b.pixel(2, 0)[1] = 50;   // half of it, in green: the largest channel counts, whichever it is
    b.pixel(3, 0)[2] = 25;   // a quarter: red at half strength, 0.5·255 = 127.5, rounded to 128
    a.pixel(4, 0)[0] = 80;   // a difference the other way round counts by its size
    HeatMap heat = difference_heatmap_scaled(a, b);
    CHECK(heat.largest == 100);
    CHECK(rgba(heat.image, 0, 0) == kBlack);
    CHECK(rgba(heat.image, 1, 0) == kYellow);
    CHECK(rgba(heat.image, 2, 0) == kRed);
    CHECK(rgba(heat.image, 3, 0) == std::array<int, 4>{128, 0, 0, 255});
    // 80/100 of the scale: red full, green (0.8·2 − 1)·255 = 153.
    CHECK(rgba(heat.image, 4, 0) == std::array<int, 4>{255, 153, 0, 255});
    CHECK(heat.legend ==
          "black 0 to yellow 100/255 (the largest difference, written in its top left corner); "
          "blue: covered in one image only");
}

TEST_CASE("the heat map shows pixels covered in one image only in blue and leaves them out of the scale",
          "[heatmap]") {
    Image a(8, 4), b(8, 4);  // neither covered: their colours are compared as the background
    a.pixel(0, 0)[0] = 10;
    b.pixel(5, 2)[3] = 255;  // covered in b only, with a difference far larger than the scale's
    b.pixel(5, 2)[0] = 250;
    HeatMap heat = difference_heatmap_scaled(a, b);
    CHECK(heat.largest == 10);  // 250 would be the largest if the blue pixel were counted
    CHECK(rgba(heat.image, 5, 2) == kBlue);
    CHECK(rgba(heat.image, 0, 0) == kYellow);
    CHECK(rgba(heat.image, 7, 3) == kBlack);
}

TEST_CASE("the heat map of equal images is black with a zero scale", "[heatmap]") {
    Image a(8, 4);
    cover(a);
    HeatMap heat = difference_heatmap_scaled(a, a);
    CHECK(heat.largest == 0);  // no division by the zero scale: every pixel black
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) CHECK(rgba(heat.image, x, y) == kBlack);
    CHECK_THAT(heat.legend, ContainsSubstring("yellow 0/255"));
}

TEST_CASE("the heat map's legend is drawn where it fits and at twice the size from 512 pixels", "[heatmap]") {
    // "0/255" is 5 glyphs: the box is 2 + 16 + 2 + 4·5 + 1 = 41 pixels wide and 9 high, and the image
    // must be 41 wide and 12 high for it.
    SECTION("41×12: the box, the ramp from black to yellow and the digits") {
        Image a(41, 12);
        HeatMap heat = difference_heatmap_scaled(a, a);
        CHECK(rgba(heat.image, 0, 0) == kGrey);
        CHECK(rgba(heat.image, 40, 8) == kGrey);
        CHECK(rgba(heat.image, 40, 9) == kBlack);  // below the box
        CHECK(rgba(heat.image, 2, 2) == kBlack);   // the ramp's first column, 0
        CHECK(rgba(heat.image, 17, 6) == kYellow);  // its last, 1
        // The '0' at x = 20, y = 2: rows 7, 5, …: the top row three white pixels, then white, grey, white.
        CHECK(rgba(heat.image, 20, 2) == kWhite);
        CHECK(rgba(heat.image, 22, 2) == kWhite);
        CHECK(rgba(heat.image, 20, 3) == kWhite);
        CHECK(rgba(heat.image, 21, 3) == kGrey);
        // The '/' four pixels on, at x = 24: its top row is the right column only.
        CHECK(rgba(heat.image, 24, 2) == kGrey);
        CHECK(rgba(heat.image, 26, 2) == kWhite);
    }
    SECTION("40 wide or 11 high: no legend") {
        Image narrow(40, 12), low(41, 11);
        HeatMap narrow_heat = difference_heatmap_scaled(narrow, narrow);
        HeatMap low_heat = difference_heatmap_scaled(low, low);
        CHECK(rgba(narrow_heat.image, 0, 0) == kBlack);
        CHECK(rgba(low_heat.image, 0, 0) == kBlack);
    }
    SECTION("512×512: each font pixel 2×2, the box 82 wide and 18 high") {
        Image a(512, 512);
        HeatMap heat = difference_heatmap_scaled(a, a);
        CHECK(rgba(heat.image, 81, 17) == kGrey);
        CHECK(rgba(heat.image, 82, 0) == kBlack);
        CHECK(rgba(heat.image, 0, 18) == kBlack);
        // The '0' at (40, 4): its top row 7 is 6 × 2 white pixels, its second row 5 white, grey, white.
        CHECK(rgba(heat.image, 40, 4) == kWhite);
        CHECK(rgba(heat.image, 45, 5) == kWhite);
        CHECK(rgba(heat.image, 41, 3) == kGrey);  // above the glyph: the box
        CHECK(rgba(heat.image, 42, 6) == kGrey);
        CHECK(rgba(heat.image, 44, 7) == kWhite);
    }
}

TEST_CASE("the heat map refuses images of different sizes", "[heatmap]") {
    CHECK_THROWS_MATCHES(difference_heatmap_scaled(Image(8, 4), Image(8, 5)), std::invalid_argument,
                         Message("difference_heatmap_scaled: the images differ in size"));
    CHECK_THROWS_MATCHES(difference_heatmap_scaled(Image(8, 4), Image(4, 8)), std::invalid_argument,
                         Message("difference_heatmap_scaled: the images differ in size"));
}

TEST_CASE("the heat map is scaled to the largest difference and writes it", "[core][conformant]") {
    Image a(64, 32), b(64, 32);
    for (std::size_t i = 3; i < a.rgba.size(); i += 4) a.rgba[i] = b.rgba[i] = 255;
    b.pixel(40, 20)[0] = 6;  // the one difference: 6/255
    HeatMap heat = difference_heatmap_scaled(a, b);
    CHECK(heat.largest == 6);
    CHECK_THAT(heat.legend, Catch::Matchers::ContainsSubstring("yellow 6/255"));
    CHECK(heat.image.pixel(40, 20)[0] == 255);  // the largest is full yellow
    CHECK(heat.image.pixel(40, 20)[1] == 255);
    CHECK(heat.image.pixel(0, 0)[0] == 64);  // the legend's box in the corner
}
