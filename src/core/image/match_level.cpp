// The level of the match: exact on llvmpipe, whose choices the reference follows, conformant on every
// other GL; and the record in the PNG that says what drew an image.
#include "phonglab/core/image/match_level.h"

#include <cstdio>
#include <cstring>

namespace phonglab {

std::string level_name(MatchLevel level) {
    return level == MatchLevel::exact ? "exact" : "conformant";
}

std::optional<MatchLevel> parse_level(const std::string& name) {
    if (name == "exact") return MatchLevel::exact;
    if (name == "conformant") return MatchLevel::conformant;
    return std::nullopt;
}

std::string encode_drawn_by(const DrawnBy& d) {
    std::string text = "backend=" + d.backend + " samples=" + std::to_string(d.samples);
    if (d.backend == "gl") text += " subpixel-bits=" + std::to_string(d.subpixel_bits) + " renderer=" + d.renderer;
    return text;
}

std::optional<DrawnBy> decode_drawn_by(const std::string& text) {
    DrawnBy d;
    char backend[32] = {};
    int consumed = 0;
    if (std::sscanf(text.c_str(), "backend=%31s samples=%d%n", backend, &d.samples, &consumed) != 2) return std::nullopt;
    d.backend = backend;
    std::string rest = text.substr(static_cast<std::size_t>(consumed));
    if (d.backend != "gl") return rest.empty() ? std::optional<DrawnBy>(d) : std::nullopt;
    int renderer_at = 0;
    if (std::sscanf(rest.c_str(), " subpixel-bits=%d renderer=%n", &d.subpixel_bits, &renderer_at) != 1 ||
        renderer_at == 0)
        return std::nullopt;
    d.renderer = rest.substr(static_cast<std::size_t>(renderer_at));
    return d;
}

bool is_llvmpipe(const std::string& gl_renderer) {
    return gl_renderer.rfind("llvmpipe", 0) == 0;
}

MatchLevel level_for_renderer(const std::string& gl_renderer, std::string* why) {
    bool exact = is_llvmpipe(gl_renderer);
    if (why)
        *why = exact ? "drawn by llvmpipe, whose rules the reference follows"
                     : "drawn by \"" + gl_renderer + "\", not llvmpipe: held to what GL allows any rasterizer";
    return exact ? MatchLevel::exact : MatchLevel::conformant;
}

MatchLevel level_for_images(const std::optional<DrawnBy>& a, const std::optional<DrawnBy>& b,
                            const std::string& name_a, const std::string& name_b, std::string* why) {
    std::string said;
    for (const auto* side : {&a, &b}) {
        const std::optional<DrawnBy>& d = *side;
        if (!d || d->backend != "gl" || is_llvmpipe(d->renderer)) continue;
        level_for_renderer(d->renderer, &said);
        if (why) *why = (side == &a ? name_a : name_b) + " " + said;
        return MatchLevel::conformant;
    }
    for (const auto* side : {&a, &b})
        if (*side && (*side)->backend == "gl") {
            if (why) *why = (side == &a ? name_a : name_b) + " drawn by llvmpipe, whose rules the reference follows";
            return MatchLevel::exact;
        }
    if (why)
        *why = a || b ? "no GL image among them: CPU renders are held to the exact level"
                      : "neither image records what drew it: the exact level, as for llvmpipe";
    return MatchLevel::exact;
}

}  // namespace phonglab
