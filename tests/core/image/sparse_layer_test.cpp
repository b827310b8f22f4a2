// Sparse layers and the conformant ties file built from them: the same pixels as the whole layers,
// in the layout that any size render takes can be written in, and the layout written before still read.
#include "catch_compat.h"

#include <cinttypes>
#include <cstdio>
#include <string>

#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/image/sparse_layer.h"
#include "test_files.h"

using namespace phonglab;

namespace {

Image gradient(int width, int height) {
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 7);
            p[1] = static_cast<std::uint8_t>(y * 5);
            p[2] = 40;
            p[3] = (x + y) % 3 == 0 ? 0 : 255;
        }
    return image;
}

// The image with `count` pixels changed, from `first` on, every `step`-th.
Image with_changes(const Image& image, int first, int step, int count, std::uint8_t red) {
    Image layer = image;
    for (int k = 0; k < count; ++k) layer.rgba[static_cast<std::size_t>(first + k * step) * 4] = red;
    return layer;
}

}  // namespace

TEST_CASE("a sparse layer holds exactly the pixels where the layer differs, and gives the layer back", "[ties]") {
    Image image = gradient(37, 23), layer = with_changes(image, 3, 11, 20, 250);
    SparseLayer sparse = sparse_layer(image, layer);
    CHECK(sparse.entries.size() == count_ties(image, layer));
    CHECK(sparse.entries.size() == 20);
    CHECK(dense_layer(sparse, image) == layer);
    CHECK(dense_layer(sparse_layer(image, image), image) == image);
    CHECK_THROWS_AS(dense_layer(sparse, gradient(36, 23)), std::invalid_argument);

    // Against another image: where the images differ and the layer has no entry, it showed the first's.
    Image other = with_changes(image, 4, 11, 5, 1);
    CHECK(dense_layer(rebased(sparse, image, other), other) == layer);
    Image second = with_changes(image, 3, 22, 15, 9);  // some pixels the first layer marks, some it does not
    CHECK(count_marked({sparse, sparse_layer(image, second)}) == count_ties(image, {layer, second}));
}

TEST_CASE("the conformant ties file keeps each layer after the first in a chunk of its own", "[ties]") {
    Image image = gradient(64, 48);
    std::vector<Image> layers = {with_changes(image, 5, 13, 30, 200), with_changes(image, 6, 17, 9, 3),
                                 with_changes(image, 100, 1, 40, 77)};
    std::vector<SparseLayer> sparse;
    for (const Image& layer : layers) sparse.push_back(sparse_layer(image, layer));
    std::string png = encode_sparse_conformant_ties_png(image, sparse, 4);
    CHECK(png == encode_conformant_ties_png(image, layers, 4));
    CHECK(find_png_chunks(png, "phLA", "T.png").size() == 2);
    CHECK(decode_png(png, "T.png") == layers.front());  // what an image viewer shows: the first layer
    test::TempDir dir;
    test::write_bytes(dir / "R.conformant.png", png);
    TiesFile ties = load_ties_png(dir / "R.conformant.png");
    CHECK(ties.layers_in_chunks);
    CHECK(ties.layers == layers);
    CHECK(ties_belong_to(ties, image));

    // A layer's chunk gone: refused, not read as fewer layers.
    std::string cut = png;
    std::size_t chunk = cut.rfind("phLA") - 4;
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length = (length << 8) | static_cast<unsigned char>(cut[chunk + i]);
    cut.erase(chunk, length + 12);
    test::write_bytes(dir / "cut.png", cut);
    CHECK_THROWS_WITH(load_ties_png(dir / "cut.png"), Catch::Matchers::ContainsSubstring("records 3 layers but holds 2"));
}

TEST_CASE("a conformant ties file with its layers one above the other, as written before, still reads", "[ties]") {
    Image image = gradient(30, 20);
    std::vector<Image> layers = {with_changes(image, 5, 13, 10, 200), with_changes(image, 9, 7, 4, 3)};
    Image stacked(30, 40);
    std::copy(layers[0].rgba.begin(), layers[0].rgba.end(), stacked.rgba.begin());
    std::copy(layers[1].rgba.begin(), layers[1].rgba.end(), stacked.rgba.begin() + layers[0].rgba.size());
    char record[128];
    std::snprintf(record, sizeof record, "of=30x20 fnv1a64=%016" PRIx64 " marked=%zu", image_fingerprint(image),
                  count_ties(image, layers));
    std::string png = add_png_text(encode_png(stacked), "phonglab-ties", record);
    png = add_png_text(std::move(png), "phonglab-level", "conformant subpixel-bits=4 layers=2");
    test::TempDir dir;
    test::write_bytes(dir / "old.conformant.png", png);
    TiesFile ties = load_ties_png(dir / "old.conformant.png");
    CHECK_FALSE(ties.layers_in_chunks);
    CHECK(ties.layers == layers);
    CHECK(ties_belong_to(ties, image));
}
