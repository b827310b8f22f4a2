// The image match: each of the three checks and the background shown both passing and failing,
// on hand-made images whose figures can be counted by hand.
#include "catch_compat.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "phonglab/core/image/image_compare.h"

using namespace phonglab;

namespace {

constexpr int kSize = 40;

// A dark-blue background (alpha 0) with the rectangle [x0, x1) × [y0, y1) covered in a gentle
// gradient of 2/255 a pixel, so that a one-pixel shift stays within the edge tolerance.
Image rectangle(int x0, int x1, int y0, int y1) {
    Image image(kSize, kSize);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
            p[0] = in ? static_cast<std::uint8_t>(100 + 2 * x) : 0;
            p[1] = in ? static_cast<std::uint8_t>(50 + 2 * y) : 0;
            p[2] = in ? 80 : 30;
            p[3] = in ? 255 : 0;
        }
    }
    return image;
}

Image square() {
    return rectangle(10, 30, 10, 30);
}

void add(Image& image, int x, int y, int channel, int amount) {
    image.pixel(x, y)[channel] = static_cast<std::uint8_t>(image.pixel(x, y)[channel] + amount);
}

}  // namespace

TEST_CASE("identical images match with zero figures", "[compare]") {
    Comparison c = compare_images(square(), square());
    CHECK(c.matches());
    CHECK(c.coverage_mismatch == 0);
    CHECK(c.silhouette_pixels == 76);     // the 20×20 square's rim: 4·20 − 4
    CHECK(c.interior_pixels == 18 * 18);  // all 8 neighbours covered
    CHECK(c.edge_pixels == 76);           // the rest of the covered pixels
    CHECK(c.edge_within == 76);
    CHECK(c.interior_max_diff == 0);
    CHECK(c.interior_mean_diff == 0.0);
    CHECK(c.background_mismatch == 0);
}

TEST_CASE("a one-pixel shift of an edge passes coverage and the edge band", "[compare]") {
    Image gpu = rectangle(11, 30, 10, 30), reference = square();  // the left edge one pixel in
    Comparison c = compare_images(gpu, reference);
    INFO(describe(c));
    CHECK(c.coverage_mismatch == 20);
    CHECK(c.coverage_ok);
    CHECK(c.edge_ok);
    CHECK(c.edge_within == c.edge_pixels);
    CHECK(c.interior_ok);
    CHECK(c.matches());
}

TEST_CASE("an interior change of 3/255 fails the interior check, 2/255 passes", "[compare]") {
    Image gpu = square();
    add(gpu, 20, 15, 1, 2);
    Comparison within = compare_images(gpu, square());
    CHECK(within.interior_ok);
    CHECK(within.interior_max_diff == 2);
    add(gpu, 20, 15, 1, 1);
    Comparison beyond = compare_images(gpu, square());
    INFO(describe(beyond));
    CHECK_FALSE(beyond.interior_ok);
    CHECK_FALSE(beyond.matches());
    CHECK(beyond.interior_max_diff == 3);
    CHECK(beyond.worst_x == 20);
    CHECK(beyond.worst_y == 15);
    CHECK(beyond.interior_mean_diff == Approx(3.0 / (18 * 18)));
    CHECK(beyond.coverage_ok);  // the other checks are not disturbed
    CHECK(beyond.edge_ok);
}

TEST_CASE("a coverage change beyond the silhouette fails the coverage check", "[compare]") {
    // 81 extra covered pixels against the reference square's 76-pixel rim.
    Comparison c = compare_images(rectangle(0, 9, 0, 9), square());
    CHECK(c.coverage_mismatch == 81 + 20 * 20);
    CHECK_FALSE(c.coverage_ok);
    Image gpu = square();
    for (int x = 0; x < 9; ++x)
        for (int y = 0; y < 9; ++y) gpu.pixel(x, y)[3] = 255;
    Comparison extra = compare_images(gpu, square());
    CHECK(extra.coverage_mismatch == 81);
    CHECK_FALSE(extra.coverage_ok);
    // A whole extra row along the square, 20 pixels, is within the allowance.
    Comparison thin = compare_images(rectangle(10, 30, 10, 31), square());
    CHECK(thin.coverage_mismatch == 20);
    CHECK(thin.coverage_ok);
    // The allowance is the shorter silhouette, whichever side it is on: a single covered pixel allows one.
    Comparison dot = compare_images(rectangle(30, 32, 30, 31), rectangle(30, 31, 30, 31));
    CHECK(dot.silhouette_pixels == 1);
    CHECK(dot.coverage_mismatch == 1);
    CHECK(dot.coverage_ok);
    CHECK(compare_images(rectangle(30, 31, 30, 31), rectangle(30, 32, 30, 31)).silhouette_pixels == 1);
}

TEST_CASE("the edge band fails when edge pixels differ beyond a one-pixel shift", "[compare]") {
    Image gpu = square();
    add(gpu, 10, 20, 0, 40);  // a rim pixel: no pixel within one of it is within 5/255
    Comparison c = compare_images(gpu, square());
    INFO(describe(c));
    CHECK(c.edge_pixels == 76);
    CHECK(c.edge_within == 75);
    CHECK_FALSE(c.edge_ok);  // 75/76 = 98.7 % < 99.9 %
    CHECK(c.interior_ok);
    // The same change is accepted where the required share allows one pixel in 76.
    CompareTolerances lenient;
    lenient.edge_fraction = 0.98;
    CHECK(compare_images(gpu, square(), lenient).edge_ok);
    // And a smaller change is within edge_max.
    Image close = square();
    add(close, 10, 20, 0, 5);
    CHECK(compare_images(close, square()).edge_ok);
}

TEST_CASE("the silhouette includes covered pixels on the image border", "[compare]") {
    Comparison corner = compare_images(rectangle(0, 10, 0, 10), rectangle(0, 10, 0, 10));
    CHECK(corner.silhouette_pixels == 36);  // the 10×10 block's rim, two sides of it on the border
    Comparison full = compare_images(rectangle(0, kSize, 0, kSize), rectangle(0, kSize, 0, kSize));
    CHECK(full.silhouette_pixels == 4 * kSize - 4);  // only the border: no pixel inside lacks a neighbour
}

TEST_CASE("the edge band compares coverage too: a covered pixel in the background's colour is no match",
          "[compare]") {
    Image gpu = square();
    gpu.pixel(3, 3)[3] = 255;  // far from the square, RGB equal to the background's
    Comparison c = compare_images(gpu, square());
    CHECK(c.coverage_mismatch == 1);
    CHECK(c.coverage_ok);
    CHECK(c.edge_within == c.edge_pixels - 1);
    CHECK_FALSE(c.edge_ok);
}

TEST_CASE("the edge band looks both ways", "[compare]") {
    // A bright rim pixel in one image only: the other image's pixel there is matched by a neighbour
    // (the gradient is 2/255 a pixel), so only the check from the bright side catches it.
    Image bright = square();
    bright.pixel(29, 20)[0] = 250;
    bright.pixel(29, 20)[1] = 250;
    Comparison in_gpu = compare_images(bright, square());
    CHECK(in_gpu.edge_within == in_gpu.edge_pixels - 1);
    CHECK_FALSE(in_gpu.edge_ok);
    Comparison in_reference = compare_images(square(), bright);
    CHECK(in_reference.edge_within == in_reference.edge_pixels - 1);
    CHECK_FALSE(in_reference.edge_ok);
}

TEST_CASE("the background must match exactly", "[compare]") {
    Image gpu = square();
    add(gpu, 2, 35, 2, 1);
    Comparison c = compare_images(gpu, square());
    CHECK(c.background_mismatch == 1);
    CHECK_FALSE(c.background_ok);
    CHECK_FALSE(c.matches());
    CHECK(c.coverage_ok);
    CHECK(c.interior_ok);
}

TEST_CASE("images of different sizes throw", "[compare]") {
    Image other(kSize, kSize + 1);
    CHECK_THROWS_AS(compare_images(square(), other), std::invalid_argument);
    CHECK_THROWS_AS(difference_heatmap(square(), other), std::invalid_argument);
    CHECK_THROWS_WITH(compare_images(square(), other), Catch::Matchers::ContainsSubstring("40x40") && Catch::Matchers::ContainsSubstring("40x41"));
}

TEST_CASE("describe prints one line a check with its verdict", "[compare]") {
    Image gpu = square();
    add(gpu, 20, 15, 1, 3);
    std::string text = describe(compare_images(gpu, square()));
    INFO(text);
    CHECK(std::count(text.begin(), text.end(), '\n') == 5);
    CHECK(text.find("coverage:   0 pixels covered in one image only, allowed 76 (the shorter silhouette): PASS") !=
          std::string::npos);
    CHECK(text.find("interior:   324 pixels, max 3/255 at (20, 15)") != std::string::npos);
    CHECK(text.find("allowed 2/255: FAIL") != std::string::npos);
    CHECK(text.find("edge band:  76 of 76 pixels within 5/255") != std::string::npos);
    CHECK(text.find("background: 0 pixels differ, allowed 0: PASS") != std::string::npos);
}

TEST_CASE("the heat map: black where equal, red to yellow with the difference, blue for coverage",
          "[compare]") {
    Image reference = square(), gpu = square();
    add(gpu, 12, 12, 0, 4);
    add(gpu, 13, 12, 1, 8);
    add(gpu, 14, 12, 2, 16);
    add(gpu, 15, 12, 2, 60);
    gpu.pixel(2, 2)[3] = 255;  // covered in the GPU image only
    Image heat = difference_heatmap(gpu, reference);
    auto colour = [&](int x, int y) {
        const std::uint8_t* p = heat.pixel(x, y);
        return std::array<int, 4>{p[0], p[1], p[2], p[3]};
    };
    CHECK(colour(20, 20) == std::array<int, 4>{0, 0, 0, 255});
    CHECK(colour(35, 35) == std::array<int, 4>{0, 0, 0, 255});      // background, equal
    CHECK(colour(12, 12) == std::array<int, 4>{128, 0, 0, 255});    // 4/255: half-way to red
    CHECK(colour(13, 12) == std::array<int, 4>{255, 0, 0, 255});    // 8/255: red
    CHECK(colour(14, 12) == std::array<int, 4>{255, 255, 0, 255});  // 16/255: yellow
    CHECK(colour(15, 12) == std::array<int, 4>{255, 255, 0, 255});  // beyond: still yellow
    CHECK(colour(2, 2) == std::array<int, 4>{0, 0, 255, 255});
}

TEST_CASE("resolve_ties takes, per tie, the outcome nearer the GPU's pixel", "[compare]") {
    Image reference(2, 1), alternative(2, 1), gpu(2, 1);
    for (Image* image : {&reference, &alternative, &gpu})
        std::fill(image->rgba.begin(), image->rgba.end(), 255);
    reference.pixel(0, 0)[0] = 10;  // a tie: the GPU drew the alternative (200)
    alternative.pixel(0, 0)[0] = 200;
    gpu.pixel(0, 0)[0] = 199;
    reference.pixel(1, 0)[1] = 40;  // a tie: the GPU drew the reference's outcome (40)
    alternative.pixel(1, 0)[1] = 90;
    gpu.pixel(1, 0)[1] = 41;
    TieResolution resolved = resolve_ties(gpu, reference, alternative);
    CHECK(int{resolved.image.pixel(0, 0)[0]} == 200);
    CHECK(int{resolved.image.pixel(1, 0)[1]} == 40);
    CHECK(resolved.marked == 2);
    CHECK(resolved.used == 1);
    CHECK_THROWS_AS(resolve_ties(Image(3, 1), reference, alternative), std::invalid_argument);
}
