// Which level of the image match holds two images to (docs/image-match.md), and the record of what
// drew an image that `phonglab render` writes into its PNG so that `compare` can choose.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace phonglab {

// exact: the reference follows llvmpipe's choices and the GPU image must be it, within the stated
// tolerances. conformant: where the GL specification lets a rasterizer choose, either outcome.
enum class MatchLevel { exact, conformant };
std::string level_name(MatchLevel level);  // "exact" | "conformant"
std::optional<MatchLevel> parse_level(const std::string& name);

// What drew an image: the backend (gl, reference, exact), and for gl the GL_RENDERER string, its
// GL_SUBPIXEL_BITS and the samples per pixel. Kept in a tEXt chunk "phonglab-drawn-by".
struct DrawnBy {
    std::string backend;
    int samples = 1;
    int subpixel_bits = 0;  // gl only
    std::string renderer;   // gl only
};
inline constexpr std::string_view kDrawnByKeyword = "phonglab-drawn-by";

// "backend=gl samples=1 subpixel-bits=8 renderer=llvmpipe (LLVM 15.0.6, 256 bits)": the renderer last.
std::string encode_drawn_by(const DrawnBy& drawn_by);
std::optional<DrawnBy> decode_drawn_by(const std::string& text);  // nullopt for another form

// The reference's rules are llvmpipe's: a renderer string that starts with "llvmpipe".
bool is_llvmpipe(const std::string& gl_renderer);

// The level for a GL renderer: exact on llvmpipe, else conformant; `why` says so in a sentence.
MatchLevel level_for_renderer(const std::string& gl_renderer, std::string* why = nullptr);

// The level for two images from their records: conformant where either was drawn by a GL other than
// llvmpipe, else exact (llvmpipe, two CPU renders, or images without a record); `why` says which.
MatchLevel level_for_images(const std::optional<DrawnBy>& a, const std::optional<DrawnBy>& b,
                            const std::string& name_a, const std::string& name_b, std::string* why);

}  // namespace phonglab
