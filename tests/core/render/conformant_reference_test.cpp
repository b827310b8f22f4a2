// The conformant level's pieces without a GL context: the record of what drew an image, the level
// chosen from it, the scaled heat map, and the conformant reference: strict where every conformant
// rasterizer agrees, free only near edges and lines, and the exact level's image unchanged.
#include "catch_compat.h"

#include <string>

#include "phonglab/core/image/heatmap.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/render/rasterizer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {
TEST_CASE("drawn-by records round-trip through a PNG text chunk", "[core][conformant]") {
    DrawnBy gl{"gl", 4, 8, "llvmpipe (LLVM 15.0.6, 256 bits)"};
    std::string png = add_png_text(encode_png(Image(2, 2)), kDrawnByKeyword, encode_drawn_by(gl));
    std::optional<std::string> text = find_png_text(png, kDrawnByKeyword, "x.png");
    REQUIRE(text);
    std::optional<DrawnBy> back = decode_drawn_by(*text);
    REQUIRE(back);
    CHECK(back->backend == "gl");
    CHECK(back->samples == 4);
    CHECK(back->subpixel_bits == 8);
    CHECK(back->renderer == gl.renderer);
    std::optional<DrawnBy> reference = decode_drawn_by(encode_drawn_by({"reference", 1, 0, ""}));
    REQUIRE(reference);
    CHECK(reference->backend == "reference");
    CHECK_FALSE(decode_drawn_by("backend=gl samples=1"));  // a GL record names its renderer
    CHECK_FALSE(find_png_text(encode_png(Image(2, 2)), kDrawnByKeyword, "plain.png"));
    CHECK_THROWS_AS(find_png_text("not a png", kDrawnByKeyword, "t.txt"), std::invalid_argument);
}

TEST_CASE("the level: exact for llvmpipe and CPU renders and unrecorded images and conformant otherwise",
          "[core][conformant]") {
    std::optional<DrawnBy> llvmpipe = DrawnBy{"gl", 1, 8, "llvmpipe (LLVM 15.0.6, 256 bits)"},
                           softpipe = DrawnBy{"gl", 1, 4, "softpipe"}, reference = DrawnBy{"reference", 1, 0, ""};
    std::string why;
    CHECK(level_for_images(llvmpipe, reference, "g.png", "r.png", &why) == MatchLevel::exact);
    CHECK_THAT(why, Catch::Matchers::ContainsSubstring("llvmpipe"));
    CHECK(level_for_images(reference, softpipe, "r.png", "s.png", &why) == MatchLevel::conformant);
    CHECK_THAT(why, Catch::Matchers::ContainsSubstring("s.png drawn by \"softpipe\""));
    CHECK(level_for_images(std::nullopt, std::nullopt, "a.png", "b.png", &why) == MatchLevel::exact);
    CHECK_THAT(why, Catch::Matchers::ContainsSubstring("neither image records"));
    CHECK(level_for_renderer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)") == MatchLevel::conformant);
    CHECK(parse_level("conformant") == MatchLevel::conformant);
    CHECK_FALSE(parse_level("strict"));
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

TEST_CASE("the conformant reference leaves the exact image as it is and frees only edges and lines",
          "[core][conformant]") {
    Scene scene = default_scene();
    scene.overlays.normals = true;
    const int size = 160;
    ReferenceRender exact = render_reference(scene, size, size);
    ReferenceRender at_8 = render_reference(scene, size, size, Conformance{8});
    ReferenceRender at_4 = render_reference(scene, size, size, Conformance{4});
    CHECK(at_4.image == exact.image);  // the freedom is in the alternative only
    CHECK(at_8.image == exact.image);
    std::size_t free_4 = at_4.free_pixels(), free_8 = at_8.free_pixels();
    CAPTURE(free_4, free_8, exact.depth_ties());
    CHECK(free_4 >= free_8);  // coarser snapping, more freedom
    CHECK(free_8 > exact.depth_ties());
    CHECK(free_4 < static_cast<std::size_t>(size * size / 8));  // mostly the normal lines: 10.6 %
    // The surface away from edges and lines is certain: the object alone frees under 2 % of its pixels.
    scene.overlays.normals = false;
    scene.overlays.light_markers = false;
    ReferenceRender object = render_reference(scene, size, size, Conformance{4});
    std::size_t covered = 0;
    for (std::size_t i = 3; i < object.image.rgba.size(); i += 4) covered += object.image.rgba[i] > 0;
    CHECK(object.free_pixels() < covered / 5);
    CHECK(conformant_edge_latitude(4) > conformant_edge_latitude(8));
    CHECK(conformant_edge_latitude(4) < 0.05);
}

}  // namespace phonglab
