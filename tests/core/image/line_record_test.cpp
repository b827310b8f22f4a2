// The conformant level's lines judged as lines, without a GL context: the reference's record of its
// lines, that record as text and in the ties file's chunk, and a stand-in GPU (the reference's own
// image with one line cut short) that the per-pixel checks let through and the line check does not.
#include "catch_compat.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_json.h"

using namespace phonglab;

namespace {

constexpr int kSize = 384;

// The example scene with normal lines (N = 16) at twice their length: up to about 25 px at this size,
// so that a tenth of a line is more than GL's one fragment.
Scene long_normals(bool shown = true) {
    Scene scene = load_scene(std::string(PHONGLAB_SCENES_DIR) + "/normals-shown.json");
    scene.overlays.normals = shown;
    scene.overlays.normal_length = 2.0;
    return scene;
}

const ReferenceRender& reference() {
    static const ReferenceRender render = render_reference(long_normals(), kSize, kSize, Conformance{4});
    return render;
}

// What lies under the lines: the same view without them.
const Image& beneath() {
    static const Image image = render_reference(long_normals(false), kSize, kSize).image;
    return image;
}

bool clear_at(const LineRecord& line, int u) {
    return line.clear[static_cast<std::size_t>(u - line.first + 2)];
}

// A recorded line at least 12 fragments long whose last positions and beyond are all clear, its ends
// where the diamond-exit rule puts them (no slack).
const LineRecord& line_with_clear_end() {
    for (const LineRecord& line : reference().lines)
        if (line.minor.size() >= 12 && line.slack == std::array{0, 0} && clear_at(line, line.last() - 2) && clear_at(line, line.last() - 1) &&
            clear_at(line, line.last()) && clear_at(line, line.last() + 1) && clear_at(line, line.last() + 2))
            return line;
    throw std::logic_error("no line with a clear end");
}

// The image with the line's last `count` ideal fragments taken away (what lies beneath them shown).
Image cut(Image image, const LineRecord& line, int count) {
    for (int u = line.last() - count + 1; u <= line.last(); ++u) {
        auto [x, y] = line.ideal(u);
        std::copy_n(beneath().pixel(x, y), 4, image.pixel(x, y));
    }
    return image;
}

// The conformant match as compare makes it: the ties decided as the GPU did, the checks, the lines.
Comparison match(const Image& gpu, bool judge_lines = true) {
    const ReferenceRender& r = reference();
    Comparison c = compare_images(gpu, resolve_ties(gpu, r.image, r.alternatives).image);
    if (judge_lines) add_line_check(c, gpu, r.lines);
    return c;
}

}  // namespace

TEST_CASE("lines: the reference records its lines at the conformant level only, one sample", "[core][lines]") {
    CHECK(render_reference(long_normals(), 64, 64).lines.empty());  // the exact level
    Scene multisampled = long_normals();
    multisampled.samples = 4;
    CHECK(render_reference(multisampled, 64, 64, Conformance{4}).lines.empty());
    const ReferenceRender& r = reference();
    REQUIRE(r.lines.size() > 100);
    for (const LineRecord& line : r.lines) {
        REQUIRE(line.clear.size() == line.minor.size() + 4);
        for (std::size_t k = 1; k < line.minor.size(); ++k) CHECK(std::abs(line.minor[k] - line.minor[k - 1]) <= 1);
    }
    // Every ideal fragment of a clear position is drawn in the reference's own image, in its colour.
    const LineRecord& line = line_with_clear_end();
    for (int u = line.first; u <= line.last(); ++u)
        if (clear_at(line, u)) {
            auto [x, y] = line.ideal(u);
            CHECK(std::equal(line.colour.begin(), line.colour.end(), r.image.pixel(x, y)));
        }
}

TEST_CASE("lines: a stand-in GPU with one line two fragments short fails, one short passes", "[core][lines]") {
    const ReferenceRender& r = reference();
    Comparison own = match(r.image);
    CAPTURE(describe(own));
    REQUIRE(own.matches());
    REQUIRE(own.lines_judged > 50);
    const LineRecord& line = line_with_clear_end();
    CHECK(match(cut(r.image, line, 1)).matches());  // GL allows one fragment fewer
    const Image two_short = cut(r.image, line, 2);
    CHECK(match(two_short, false).matches());  // the pixels alone allow it: each is free on its own
    Comparison judged = match(two_short);
    CAPTURE(describe(judged));
    CHECK_FALSE(judged.matches());
    CHECK(judged.lines_failed == 1);
    REQUIRE(judged.line_failures.size() == 1);
    CHECK(judged.line_failures[0].starts_with("line " + std::to_string(line.index) + " " + line.ends()));
    CHECK(describe(judged).find("lines:      " + std::to_string(own.lines_judged) + " judged as lines") !=
          std::string::npos);
    Comparison missing = match(cut(r.image, line, static_cast<int>(line.minor.size())));
    CAPTURE(describe(missing));
    CHECK_FALSE(missing.matches());
    REQUIRE(missing.line_failures.size() == 1);
    CHECK(missing.line_failures[0].find("missing") != std::string::npos);
}

TEST_CASE("lines: a line drawn two fragments too long, or a second fragment in a column, fails", "[core][lines]") {
    const LineRecord& line = line_with_clear_end();
    Image longer = reference().image;
    const double slope = static_cast<double>(line.minor.back() - line.minor.front()) / (line.last() - line.first);
    for (int u : {line.last() + 1, line.last() + 2}) {  // the extension, as for_each_reach_pixel finds it
        int m = line.minor.back() + static_cast<int>(std::lround(slope * (u - line.last())));
        std::copy(line.colour.begin(), line.colour.end(), line.x_major ? longer.pixel(u, m) : longer.pixel(m, u));
    }
    Comparison c = match(longer);
    CAPTURE(describe(c));
    CHECK_FALSE(c.lines_ok);
    Image doubled = reference().image;
    const int u = line.last() - 2;  // a clear position
    auto [x, y] = line.ideal(u);
    std::copy(line.colour.begin(), line.colour.end(), line.x_major ? doubled.pixel(x, y + 1) : doubled.pixel(x + 1, y));
    std::copy(line.colour.begin(), line.colour.end(), line.x_major ? doubled.pixel(x, y - 1) : doubled.pixel(x - 1, y));
    CHECK_FALSE(check_lines(doubled, {line}).failures.empty());
}

TEST_CASE("lines: the record's text round trip, in its own chunk, and each refusal", "[core][lines]") {
    const ReferenceRender& r = reference();
    std::string png = with_line_records(encode_png(r.image), r.image, r.lines);
    std::optional<LineRecords> back = find_line_records(png, "R.conformant.png");
    REQUIRE(back);
    CHECK(back->width == kSize);
    CHECK(back->fingerprint == image_fingerprint(r.image));
    REQUIRE(back->lines.size() == r.lines.size());
    for (std::size_t i = 0; i < r.lines.size(); ++i) {
        CHECK(back->lines[i].index == r.lines[i].index);
        CHECK(back->lines[i].minor == r.lines[i].minor);
        CHECK(back->lines[i].clear == r.lines[i].clear);
        CHECK(back->lines[i].colour == r.lines[i].colour);
        CHECK(back->lines[i].slack == r.lines[i].slack);
    }
    CHECK_FALSE(find_line_records(encode_png(r.image), "plain.png"));
    CHECK(with_line_records(encode_png(r.image), r.image, {}) == encode_png(r.image));
    const std::string header = "of=8x8 fnv1a64=0123456789abcdef lines=1\n";
    auto refusal = [](const std::string& text) {
        try {
            decode_line_records(text, "T.png");
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("accepted");
    };
    CHECK(refusal(header + "0 x 1 2 33ff66ff =+- 11111111 0 0\n") == "accepted");
    CHECK(refusal("of=8x8 lines=1\n").starts_with("T.png: its line record's header is not"));
    CHECK(refusal("of=0x8 fnv1a64=0 lines=0\n").starts_with("T.png: its line record's header is not"));
    CHECK(refusal(header) == "T.png: its line record promises 1 lines and holds 0");
    CHECK(refusal(header + "0 x 1 2 33ff66ff =+- 111111 0 0\n") ==
          "T.png: line record 1: its clear positions are not one 0 or 1 each for FIRST - 2 ... LAST + 2");
    CHECK(refusal(header + "0 x 6 2 33ff66ff =+- 1111111 0 0\n") == "T.png: line record 1: its fragments run outside the image");
    CHECK(refusal(header + "0 y 1 0 33ff66ff -=- 1111111 0 0\n") == "T.png: line record 1: its fragments run outside the image");
    CHECK(refusal(header + "0 x 1 2 33ff66ff =*- 1111111 0 0\n") == "T.png: line record 1: a step is not - = +");
    CHECK(refusal(header + "0 z 1 2 33ff66ff =+- 1111111 0 0\n") ==
          "T.png: line record 1: not INDEX x|y FIRST MINOR0 RRGGBBAA STEPS CLEAR SLACK0 SLACK1");
    CHECK(refusal(header + "0 x 1 2 33ff66ff =+- 11111111 0 -1\n") ==
          "T.png: line record 1: not INDEX x|y FIRST MINOR0 RRGGBBAA STEPS CLEAR SLACK0 SLACK1");
    CHECK(refusal(header + "-1 x 1 2 33ff66 =+- 1111111 0 0\n") ==
          "T.png: line record 1: not INDEX x|y FIRST MINOR0 RRGGBBAA STEPS CLEAR SLACK0 SLACK1");
}

// The figures of docs/image-match.md: of the pixels the conformant reference leaves free, those the
// line check holds (in the reach of a line's clear position), at 512x512 with normal lines shown.
TEST_CASE("lines: the free pixels the line check holds, printed", "[core][lines]") {
    for (const char* name : {"normals-shown", "default-lab5"}) {
        Scene scene = load_scene(std::string(PHONGLAB_SCENES_DIR) + "/" + name + ".json");
        ReferenceRender r = render_reference(scene, 512, 512, Conformance{4});
        std::vector<bool> held(r.image.rgba.size() / 4, false);
        for (const LineRecord& line : r.lines)
            for (std::size_t k = 0; k < line.clear.size(); ++k)
                if (line.clear[k])
                    for_each_reach_pixel(line, line.first - 2 + static_cast<int>(k),
                                         [&](int x, int y) { held[static_cast<std::size_t>(y) * 512 + x] = true; });
        std::size_t free = 0, free_held = 0;
        for (std::size_t p = 0; p < held.size(); ++p) {
            bool is_free = std::any_of(r.alternatives.begin(), r.alternatives.end(), [&](const Image& layer) {
                return !std::equal(layer.rgba.begin() + 4 * p, layer.rgba.begin() + 4 * p + 4, r.image.rgba.begin() + 4 * p);
            });
            free += is_free;
            free_held += is_free && held[p];
        }
        std::size_t slack = std::count_if(r.lines.begin(), r.lines.end(),
                                          [](const LineRecord& line) { return line.slack != std::array{0, 0}; });
        std::cout << name << " at 512x512: " << slack << " of the lines have an end off the diamond-exit rule's; " << free << " pixels free (" << 100.0 * free / (512.0 * 512.0)
                  << " %), " << free_held << " of them held by the line check, " << free - free_held
                  << " free on their own (" << 100.0 * (free - free_held) / (512.0 * 512.0) << " %); "
                  << r.lines.size() << " lines recorded\n";
        if (scene.overlays.normals) CHECK(free_held > 0);
    }
}
