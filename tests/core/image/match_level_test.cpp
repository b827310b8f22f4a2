// The match level and the drawn-by record: the level names, the record's text written and read
// back field by field, the forms it refuses, and the level two images are held to with the
// sentence that says why.
#include "catch_compat.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/image/png_text.h"

using namespace phonglab;

TEST_CASE("match level names read back and nothing else is a level", "[match_level]") {
    CHECK(level_name(MatchLevel::exact) == "exact");
    CHECK(level_name(MatchLevel::conformant) == "conformant");
    CHECK(parse_level("exact") == MatchLevel::exact);
    CHECK(parse_level(level_name(MatchLevel::conformant)) == MatchLevel::conformant);
    // The names are exact: another case, padding or an empty name is no level.
    CHECK_FALSE(parse_level("Exact"));
    CHECK_FALSE(parse_level("exact "));
    CHECK_FALSE(parse_level(""));
}

TEST_CASE("encode_drawn_by writes the renderer last and only for gl", "[match_level]") {
    CHECK(encode_drawn_by({"gl", 4, 8, "llvmpipe (LLVM 15.0.6, 256 bits)"}) ==
          "backend=gl samples=4 subpixel-bits=8 renderer=llvmpipe (LLVM 15.0.6, 256 bits)");
    // The CPU backends have no GL: their subpixel bits and renderer are not written.
    CHECK(encode_drawn_by({"exact", 16, 8, "ignored"}) == "backend=exact samples=16");
}

TEST_CASE("decode_drawn_by reads every field back and keeps the renderer's spaces", "[match_level]") {
    std::optional<DrawnBy> gl = decode_drawn_by("backend=gl samples=2 subpixel-bits=4 renderer=Mesa softpipe x 2");
    REQUIRE(gl);
    CHECK(gl->backend == "gl");
    CHECK(gl->samples == 2);
    CHECK(gl->subpixel_bits == 4);
    CHECK(gl->renderer == "Mesa softpipe x 2");  // everything after "renderer=" to the end

    std::optional<DrawnBy> exact = decode_drawn_by("backend=exact samples=16");
    REQUIRE(exact);
    CHECK(exact->backend == "exact");
    CHECK(exact->samples == 16);
    CHECK(exact->renderer.empty());
}

TEST_CASE("decode_drawn_by refuses records of another form", "[match_level]") {
    CHECK_FALSE(decode_drawn_by(""));
    CHECK_FALSE(decode_drawn_by("samples=1 backend=gl"));                // the fields in another order
    CHECK_FALSE(decode_drawn_by("backend=reference"));                   // no samples
    CHECK_FALSE(decode_drawn_by("backend=reference samples=1 extra"));   // a CPU record ends after samples
    CHECK_FALSE(decode_drawn_by("backend=gl samples=1 subpixel-bits=8"));  // a GL record names its renderer
    CHECK_FALSE(decode_drawn_by("backend=gl samples=1 renderer=llvmpipe"));  // and its subpixel bits
}

TEST_CASE("is_llvmpipe and level_for_renderer: exact only where the renderer string starts with llvmpipe",
          "[match_level]") {
    CHECK(is_llvmpipe("llvmpipe (LLVM 15.0.6, 256 bits)"));
    CHECK(is_llvmpipe("llvmpipe"));
    CHECK_FALSE(is_llvmpipe("softpipe"));
    CHECK_FALSE(is_llvmpipe("Mesa llvmpipe"));  // llvmpipe elsewhere in the string does not count
    CHECK_FALSE(is_llvmpipe(""));

    std::string why;
    CHECK(level_for_renderer("llvmpipe (LLVM 19)", &why) == MatchLevel::exact);
    CHECK(why == "drawn by llvmpipe, whose rules the reference follows");
    CHECK(level_for_renderer("AMD Radeon", &why) == MatchLevel::conformant);
    CHECK(why == "drawn by \"AMD Radeon\", not llvmpipe: held to what GL allows any rasterizer");
    CHECK(level_for_renderer("softpipe") == MatchLevel::conformant);  // no sentence asked for
}

TEST_CASE("level_for_images: conformant where either image is from another GL and the sentence names it",
          "[match_level]") {
    const std::optional<DrawnBy> llvmpipe = DrawnBy{"gl", 1, 8, "llvmpipe (LLVM 15.0.6, 256 bits)"},
                                 radeon = DrawnBy{"gl", 4, 8, "AMD Radeon"},
                                 reference = DrawnBy{"reference", 1, 0, ""}, exact = DrawnBy{"exact", 4, 0, ""};
    std::string why;
    SECTION("another GL on either side makes it conformant, named by its file") {
        CHECK(level_for_images(radeon, llvmpipe, "a.png", "b.png", &why) == MatchLevel::conformant);
        CHECK(why == "a.png drawn by \"AMD Radeon\", not llvmpipe: held to what GL allows any rasterizer");
        CHECK(level_for_images(llvmpipe, radeon, "a.png", "b.png", &why) == MatchLevel::conformant);
        CHECK(why == "b.png drawn by \"AMD Radeon\", not llvmpipe: held to what GL allows any rasterizer");
        CHECK(level_for_images(std::nullopt, radeon, "a.png", "b.png", nullptr) == MatchLevel::conformant);
    }
    SECTION("llvmpipe beside a CPU render or an unrecorded image is exact") {
        CHECK(level_for_images(reference, llvmpipe, "r.png", "g.png", &why) == MatchLevel::exact);
        CHECK(why == "g.png drawn by llvmpipe, whose rules the reference follows");
        CHECK(level_for_images(llvmpipe, std::nullopt, "g.png", "u.png", &why) == MatchLevel::exact);
        CHECK(why == "g.png drawn by llvmpipe, whose rules the reference follows");
    }
    SECTION("CPU renders and unrecorded images are exact, said two ways") {
        CHECK(level_for_images(reference, exact, "r.png", "e.png", &why) == MatchLevel::exact);
        CHECK(why == "no GL image among them: CPU renders are held to the exact level");
        CHECK(level_for_images(std::nullopt, exact, "u.png", "e.png", &why) == MatchLevel::exact);
        CHECK(why == "no GL image among them: CPU renders are held to the exact level");
        CHECK(level_for_images(std::nullopt, std::nullopt, "u.png", "v.png", &why) == MatchLevel::exact);
        CHECK(why == "neither image records what drew it: the exact level, as for llvmpipe");
    }
    SECTION("a CPU record's renderer field does not make it a GL image") {
        const std::optional<DrawnBy> odd = DrawnBy{"reference", 1, 0, "AMD Radeon"};
        CHECK(level_for_images(odd, reference, "o.png", "r.png", &why) == MatchLevel::exact);
    }
}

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
