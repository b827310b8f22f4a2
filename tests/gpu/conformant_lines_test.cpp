// The conformant level's lines judged as lines on whatever context runs the suite (llvmpipe, and
// softpipe in its own registration): the GPU's normal lines conform, and normal lines a tenth
// shorter or longer, one line missing or its outer part, and all lines moved by two pixels fail,
// each with lines long enough (twice the default length, up to about 34 px at 512x512) that the
// error is more than GL's one fragment.
#include "catch_compat.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "gpu_test_support.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab {
namespace {

constexpr int kSize = 512;

Scene normals(double length, bool shown = true) {
    Scene scene = load_scene(std::string(PHONGLAB_SCENES_DIR) + "/normals-shown.json");
    scene.overlays.normal_length = length;
    scene.overlays.normals = shown;
    return scene;
}

const ReferenceRender& reference() {
    static const ReferenceRender render =
        render_reference(normals(2.0), kSize, kSize, Conformance{test::sweep_context().subpixel_bits});
    return render;
}

// The GPU's image, each drawn once per process (a map keeps its images where they are).
const Image& gpu(double length, bool shown = true) {
    static std::map<double, Image> drawn;
    const double key = shown ? length : -1.0;
    auto found = drawn.find(key);
    if (found == drawn.end()) found = drawn.emplace(key, test::headless().render(normals(length, shown), kSize, kSize)).first;
    return found->second;
}

test::MatchResult checked(const std::string& name, const Image& image) {
    test::MatchResult result = test::check_against(name, image, reference());
    std::cout << name << ":\n" << result.report;  // the line check's figures and failures, for the log
    return result;
}

bool fails_as_lines(const std::string& name, const Image& image) {
    test::MatchResult result = checked(name, image);
    INFO(result.report);
    return !result.comparison.matches() && result.comparison.lines_failed > 0;
}

// The recorded line with the most clear positions over the background, with those pixels.
std::vector<std::array<int, 2>> outer_part(const LineRecord& line, const Image& beneath) {
    std::vector<std::array<int, 2>> pixels;
    for (std::size_t k = 0; k < line.clear.size(); ++k)
        if (line.clear[k])
            for_each_reach_pixel(line, line.first - 2 + static_cast<int>(k), [&](int x, int y) {
                if (beneath.pixel(x, y)[3] == 0) pixels.push_back({x, y});
            });
    return pixels;
}

// The GPU image with the given pixels as the GPU draws them without normal lines.
Image without(const std::vector<std::array<int, 2>>& pixels) {
    Image image = gpu(2.0);
    for (auto [x, y] : pixels) std::copy_n(gpu(2.0, false).pixel(x, y), 4, image.pixel(x, y));
    return image;
}

}  // namespace

TEST_CASE("conformant lines: the GPU's normal lines keep GL's rules for lines", "[gpu][conformant][lines]") {
    test::MatchResult result = checked("conformant-lines-base", gpu(2.0));
    INFO(result.report);
    CHECK(result.comparison.matches());
    CHECK(result.comparison.lines_judged > 50);
}

TEST_CASE("conformant lines: normal lines a tenth shorter or longer fail", "[gpu][conformant][lines]") {
    REQUIRE(checked("conformant-lines-base", gpu(2.0)).comparison.matches());
    CHECK(fails_as_lines("conformant-lines-shorter", gpu(1.8)));
    CHECK(fails_as_lines("conformant-lines-longer", gpu(2.2)));
}

TEST_CASE("conformant lines: one normal line missing, or its outer part, fails", "[gpu][conformant][lines]") {
    const Image& beneath = gpu(2.0, false);
    const LineRecord* longest = nullptr;
    std::size_t most = 0;
    for (const LineRecord& line : reference().lines)
        if (std::size_t n = outer_part(line, beneath).size(); n > most) most = n, longest = &line;
    REQUIRE(longest);
    REQUIRE(most >= 20);
    CAPTURE(longest->index, longest->ends(), most);
    CHECK(fails_as_lines("conformant-lines-outer-part", without(outer_part(*longest, beneath))));
    std::vector<std::array<int, 2>> whole;
    for (std::size_t k = 0; k < longest->clear.size(); ++k)
        for_each_reach_pixel(*longest, longest->first - 2 + static_cast<int>(k), [&](int x, int y) {
            if (x >= 0 && y >= 0 && x < kSize && y < kSize) whole.push_back({x, y});
        });
    CHECK(fails_as_lines("conformant-lines-one-missing", without(whole)));
}

TEST_CASE("conformant lines: all normal lines moved by two pixels fail", "[gpu][conformant][lines]") {
    const Image &with = gpu(2.0), &beneath = gpu(2.0, false);
    for (auto [dx, dy] : {std::array{2, 0}, std::array{0, 2}, std::array{2, 2}}) {
        Image moved = beneath;
        for (int y = 2; y + 2 < kSize; ++y)
            for (int x = 2; x + 2 < kSize; ++x)
                if (!std::equal(with.pixel(x, y), with.pixel(x, y) + 4, beneath.pixel(x, y)))
                    std::copy_n(with.pixel(x, y), 4, moved.pixel(x + dx, y + dy));
        CHECK(fails_as_lines("conformant-lines-moved-" + std::to_string(dx) + "-" + std::to_string(dy), moved));
    }
}

}  // namespace phonglab
