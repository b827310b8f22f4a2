// The ties file cannot vouch for another image, and the image match cannot be fooled by the order
// of its images or by two empty ones.
#include "catch_compat.h"

#include <algorithm>
#include <random>
#include <string>

#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "test_files.h"

using namespace phonglab;

namespace {

// A lit disc of radius r on a background: alpha 255 inside, 0 outside.
Image disc(int size, double r, int shade = 120) {
    Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            double dx = x + 0.5 - size / 2.0, dy = y + 0.5 - size / 2.0;
            bool in = dx * dx + dy * dy < r * r;
            p[0] = in ? static_cast<std::uint8_t>(shade) : 10;
            p[1] = in ? static_cast<std::uint8_t>(shade + x % 3) : 10;
            p[2] = 10;
            p[3] = in ? 255 : 0;
        }
    return image;
}

// The disc with three ties: pixels whose other outcome is a green line's colour.
Image with_ties(const Image& image) {
    Image other = image;
    for (int x : {20, 21, 22}) {
        std::uint8_t* p = other.pixel(x, 20);
        p[0] = 51, p[1] = 255, p[2] = 102, p[3] = 255;
    }
    return other;
}

}  // namespace

TEST_CASE("a ties file round-trips and belongs to its image alone", "[compare][ties]") {
    Image image = disc(40, 12), other = with_ties(image);
    TiesFile ties = decode_ties_png(encode_ties_png(image, other), "R.ties.png");
    ties.layers = {other};  // decode reads the record; load_ties_png adds the pixels
    CHECK(ties.width == 40);
    CHECK(ties.height == 40);
    CHECK(ties.marked == 3);
    CHECK(ties.fingerprint == image_fingerprint(image));
    std::string why;
    CHECK(ties_belong_to(ties, image, &why));

    SECTION("another image of the same size: another fingerprint") {
        Image another = disc(40, 12, 121);
        CHECK_FALSE(ties_belong_to(ties, another, &why));
        CHECK(why.find("fingerprint") != std::string::npos);
    }
    SECTION("one pixel changed is another image") {
        Image changed = image;
        changed.pixel(5, 5)[0] ^= 1;
        CHECK_FALSE(ties_belong_to(ties, changed, &why));
    }
    SECTION("another size") {
        CHECK_FALSE(ties_belong_to(ties, disc(41, 12), &why));
        CHECK(why.find("41x41") != std::string::npos);
    }
    SECTION("its pixels edited: more ties than recorded") {
        ties.layers[0].pixel(3, 3)[1] = 200;
        CHECK_FALSE(ties_belong_to(ties, image, &why));
        CHECK(why.find("edited") != std::string::npos);
    }
}

TEST_CASE("a conformant ties file keeps any number of layers, and reads those of one and two", "[compare][ties]") {
    Image image = disc(40, 12), first = with_ties(image), second = image, third = image;
    second.pixel(20, 20)[0] = 90;  // a third outcome at a tie of the first layer
    third.pixel(25, 25)[2] = 11;   // a snapped colour where the first two have none
    test::TempDir dir;
    for (const std::vector<Image>& layers :
         {std::vector<Image>{first}, std::vector<Image>{first, second}, std::vector<Image>{first, second, third}}) {
        const std::filesystem::path path = dir.path() / (std::to_string(layers.size()) + "-layers.conformant.png");
        save_conformant_ties_png(path, image, layers, 4);
        TiesFile ties = load_ties_png(path);
        CAPTURE(layers.size());
        CHECK(ties.conformant_subpixel_bits == 4);
        CHECK(ties.layer_count == static_cast<int>(layers.size()));
        CHECK(ties.layers == layers);
        CHECK(ties.marked == count_ties(image, layers));
        CHECK(ties_belong_to(ties, image));
    }
    // The first conformant files recorded no layer count: one layer.
    TiesFile oldest = decode_ties_png(encode_ties_png(image, first, 4), "R.conformant.png");
    CHECK(oldest.conformant_subpixel_bits == 4);
    CHECK(oldest.layer_count == 1);
    CHECK(count_ties(image, {first, second, third}) == 4);
    CHECK_THROWS_AS(encode_conformant_ties_png(image, {}, 4), std::invalid_argument);
    CHECK_THROWS_AS(encode_conformant_ties_png(image, {first, disc(41, 12)}, 4), std::invalid_argument);
}

TEST_CASE("resolve_ties takes, of every layer's outcome, the one nearest the GPU's", "[compare][ties]") {
    Image reference = disc(40, 12), first = with_ties(reference), second = reference, gpu = reference;
    second.pixel(21, 20)[0] = 60;  // the GPU drew neither the reference's nor the first layer's outcome
    gpu.pixel(21, 20)[0] = 61;
    second.pixel(30, 30)[1] = 7;   // a free pixel of the second layer only, the GPU drew the reference's
    TieResolution resolved = resolve_ties(gpu, reference, std::vector<Image>{first, second});
    CHECK(resolved.marked == 4);
    CHECK(resolved.used == 1);
    CHECK(int{resolved.image.pixel(21, 20)[0]} == 60);
    CHECK(resolved.image.pixel(30, 30)[1] == reference.pixel(30, 30)[1]);
    CHECK(resolved.image.pixel(22, 20)[1] == reference.pixel(22, 20)[1]);  // the GPU drew the reference's
    CHECK_THROWS_AS(resolve_ties(gpu, reference, std::vector<Image>{first, Image(3, 1)}), std::invalid_argument);
}

TEST_CASE("an image that is not a ties file is refused as one", "[compare][ties]") {
    Image image = disc(40, 12);
    CHECK_THROWS_WITH(decode_ties_png(encode_png(image), "X.png"), Catch::Matchers::ContainsSubstring("X.png: not a ties file"));
    CHECK_THROWS_WITH(decode_ties_png("not a png", "Y.png"), Catch::Matchers::ContainsSubstring("Y.png: not a PNG file"));
    std::string png = encode_ties_png(image, with_ties(image));
    std::string damaged = png;
    damaged[damaged.find("marked=") + 7] = '9';  // the record edited: its CRC no longer holds
    CHECK_THROWS_WITH(decode_ties_png(damaged, "T.png"), Catch::Matchers::ContainsSubstring("damaged"));
    CHECK_THROWS_AS(decode_ties_png(png.substr(0, 40), "T.png"), TiesError);  // truncated
    // Every truncation of a ties file is refused or read, never read past its end.
    for (std::size_t n = 0; n < png.size(); n += 7) {
        try {
            decode_ties_png(png.substr(0, n), "T.png");
        } catch (const TiesError&) {
        }
    }
}

TEST_CASE("resolve_ties honours only the marked pixels", "[compare][ties]") {
    Image reference = disc(40, 12), other = with_ties(reference), gpu = reference;
    gpu.pixel(20, 20)[0] = 51, gpu.pixel(20, 20)[1] = 255,
                  gpu.pixel(20, 20)[2] = 102;  // a tie, decided otherwise
    gpu.pixel(18, 18)[0] = 200;                // not a tie: must stay a difference
    TieResolution resolved = resolve_ties(gpu, reference, other);
    CHECK(resolved.marked == 3);
    CHECK(resolved.used == 1);
    CHECK(resolved.image.pixel(18, 18)[0] == reference.pixel(18, 18)[0]);
    CHECK_FALSE(compare_images(gpu, resolved.image).matches());
}

TEST_CASE("compare a b and compare b a agree: the allowance is the shorter silhouette", "[compare]") {
    // A disc and a smaller one: pixels covered in one only, between the two silhouettes' lengths.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> radius(3.0, 18.0), shrink(0.0, 3.0);
    int disagreements = 0, matches = 0, differs = 0;
    for (int k = 0; k < 200; ++k) {
        double r = radius(random);
        Image a = disc(48, r), b = disc(48, std::max(0.5, r - shrink(random)));
        Comparison ab = compare_images(a, b), ba = compare_images(b, a);
        if (ab.matches() != ba.matches() || ab.silhouette_pixels != ba.silhouette_pixels ||
            ab.coverage_mismatch != ba.coverage_mismatch || ab.interior_max_diff != ba.interior_max_diff ||
            ab.edge_within != ba.edge_within)
            ++disagreements;
        (ab.matches() ? matches : differs) += 1;
    }
    CAPTURE(matches, differs);
    CHECK(disagreements == 0);
    CHECK(matches > 0);
    CHECK(differs > 0);  // both verdicts occur: the agreement is not that of a constant
}

TEST_CASE("two empty images do not match: nothing was drawn", "[compare]") {
    Image a = disc(20, 0.0), b = a;
    Comparison c = compare_images(a, b);
    CHECK(c.both_empty());
    CHECK(c.coverage_ok);
    CHECK(c.background_ok);
    CHECK_FALSE(c.matches());
    CHECK(describe(c).find("both images are empty") != std::string::npos);
    Comparison one_drawn = compare_images(disc(20, 5), disc(20, 5));
    CHECK_FALSE(one_drawn.both_empty());
    CHECK(one_drawn.matches());
    CHECK_FALSE(compare_images(disc(20, 5), a).matches());  // drawn against empty: coverage fails
}
