// `phonglab compare`: the level of the match chosen from what drew the two images, their ties
// resolved, the checks of image_compare.h, and what does not apply to images that are not two renders
// of one scene by phonglab.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/cli/compare/compare_options.h"
#include "phonglab/core/image/heatmap.h"
#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/exit_status.h"

namespace phonglab::cli {
namespace {

struct Loaded {
    Image image;
    std::optional<DrawnBy> drawn_by;  // none: the PNG does not record what drew it
};

Loaded load(const std::string& path) {
    Loaded loaded{load_png(path), std::nullopt};
    std::string bytes = read_file_bytes(path);
    if (std::optional<std::string> text = find_png_text(bytes, kDrawnByKeyword, path))
        loaded.drawn_by = decode_drawn_by(*text);
    return loaded;
}

bool opaque(const Image& image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        if (image.rgba[i] != 255) return false;
    return true;
}

// Why the image match does not apply to these two images, or empty where it does: alpha must be
// coverage in both (an opaque image without phonglab's record is taken for a screenshot), and the two must be rasterizations of one mesh (the exact renderer ray-casts the
// analytic surface, so its outline is not the mesh's).
std::string not_comparable(const Loaded& a, const Loaded& b, const std::string& name_a, const std::string& name_b) {
    // A render whose object fills the view is opaque too, and says what drew it; a screenshot does not.
    for (const auto* side : {&a, &b})
        if (opaque(side->image) && !side->drawn_by && !opaque((side == &a ? b : a).image))
            return (side == &a ? name_a : name_b) +
                   " is opaque (alpha 255 at every pixel, as the viewer's screenshots are): alpha is not "
                   "coverage there, so the coverage, edge band and background checks do not apply. Render "
                   "the scene with `phonglab render` to compare it.";
    bool exact_a = a.drawn_by && a.drawn_by->backend == "exact", exact_b = b.drawn_by && b.drawn_by->backend == "exact";
    if (exact_a != exact_b)
        return (exact_a ? name_a : name_b) +
               " is the exact ray-cast surface: its outline is the analytic curve, not the mesh's, and it has "
               "no overlays, so the image match (one rasterization of the mesh against another) does not "
               "apply; `phonglab bench` measures a render against it (docs/accuracy.md).";
    return {};
}

// What to give instead of a ties file of the other level, naming only files that exist: the other
// level's file beside it (R.ties.png for R.conformant.png and back), or the match without --ties.
std::string other_level_hint(const std::string& given, bool conformant_given) {
    const std::filesystem::path path(given);
    const std::string stem = path.stem().string(), from = conformant_given ? ".conformant" : ".ties";
    const std::string keep_level = conformant_given ? "conformant" : "exact";
    if (stem.size() <= from.size() || !stem.ends_with(from))
        return std::string("give the image's ") + (conformant_given ? ".ties.png" : ".conformant.png") +
               " from render --backend reference, or --level " + keep_level;
    const std::string image = stem.substr(0, stem.size() - from.size()), extension = path.extension().string();
    const std::filesystem::path other = path.parent_path() / (image + (conformant_given ? ".ties" : ".conformant") + extension);
    const std::string image_path = (path.parent_path() / (image + extension)).string();
    if (std::filesystem::exists(other)) return "give " + other.string() + ", or --level " + keep_level;
    return "there is no " + other.string() + " (render writes it only where " + image_path + " has ties at the " +
           (conformant_given ? "exact" : "conformant") + " level, and it had none): leave out --ties, or add --level " +
           keep_level;
}

// The conformant ties file's record of the reference's lines (line_record.h), bound to the same image.
std::vector<LineRecord> line_records(const std::string& path, const TiesFile& ties) {
    std::optional<LineRecords> records = find_line_records(read_file_bytes(path), path);
    if (!records) return {};
    if (records->width != ties.width || records->height != ties.height || records->fingerprint != ties.fingerprint)
        throw TiesError(path + ": its line record belongs to another image than its ties record");
    return std::move(records->lines);
}

// Resolves the ties file into whichever image it belongs to; false (after saying why) where it is
// refused: not a ties file, another image's, or the other level's. At the conformant level `lines`
// gets the reference's lines and `gpu` the other image, whose lines are judged against them.
bool apply_ties(const CompareOptions& options, MatchLevel level, Image& a, Image& b, std::vector<LineRecord>& lines,
                const Image*& gpu) {
    TiesFile ties = load_ties_png(*options.ties);
    bool conformant_file = ties.conformant_subpixel_bits.has_value();
    if (conformant_file != (level == MatchLevel::conformant)) {
        std::cerr << "phonglab compare: " << *options.ties << " holds the "
                  << (conformant_file ? "conformant" : "exact") << " level's ties, and the match is at the "
                  << level_name(level) << " level: " << other_level_hint(*options.ties, conformant_file) << "\n";
        return false;
    }
    std::string why_not_b, why_not_a;
    bool for_b = ties_belong_to(ties, b, &why_not_b), for_a = !for_b && ties_belong_to(ties, a, &why_not_a);
    if (!for_b && !for_a) {
        std::cerr << "phonglab compare: " << *options.ties << " belongs to neither image: to " << options.b << ": "
                  << why_not_b << "; to " << options.a << ": " << why_not_a << "\n";
        return false;
    }
    if (conformant_file) lines = line_records(*options.ties, ties);
    gpu = for_b ? &a : &b;
    Image& reference = for_b ? b : a;
    TieResolution resolved = resolve_ties(for_b ? a : b, reference, ties.layers);
    reference = std::move(resolved.image);
    std::cout << "ties:       " << resolved.marked << " pixels of " << (for_b ? options.b : options.a)
              << " marked in " << *options.ties << ", " << resolved.used << " decided the other way";
    if (conformant_file) std::cout << " (any GL with at least " << *ties.conformant_subpixel_bits << " subpixel bits)";
    std::cout << "\n";
    return true;
}

MatchLevel choose_level(const CompareOptions& options, const Loaded& a, const Loaded& b) {
    std::string why = "forced by --level";
    MatchLevel level = options.level ? *options.level
                                     : level_for_images(a.drawn_by, b.drawn_by, options.a, options.b, &why);
    std::cout << "level:      " << level_name(level) << " (" << why << ")\n";
    if (level == MatchLevel::conformant && !options.ties)
        std::cout << "            without the reference's conformant ties (--ties R.conformant.png) its edges "
                     "and lines are held as at the exact level\n";
    return level;
}

}  // namespace

int compare_command(const CompareOptions& options) {
    Loaded a, b;
    try {
        a = load(options.a);
        b = load(options.b);
    } catch (const std::exception& error) {
        std::cerr << "phonglab compare: " << error.what() << "\n";
        return kExitBadInput;
    }
    if (a.image.width != b.image.width || a.image.height != b.image.height) {
        std::cerr << "phonglab compare: " << options.a << " is " << a.image.width << "x" << a.image.height
                  << " but " << options.b << " is " << b.image.width << "x" << b.image.height << "\n";
        return kExitBadInput;
    }
    MatchLevel level = choose_level(options, a, b);
    if (std::string reason = not_comparable(a, b, options.a, options.b); !reason.empty()) {
        std::cout << reason << "\nnot comparable\n";
        return kExitFailure;
    }
    std::vector<LineRecord> lines;
    const Image* gpu = nullptr;
    try {
        if (options.ties && !apply_ties(options, level, a.image, b.image, lines, gpu)) return kExitBadInput;
    } catch (const std::exception& error) {
        std::cerr << "phonglab compare: " << error.what() << "\n";
        return kExitBadInput;
    }
    Comparison comparison = compare_images(a.image, b.image);
    if (gpu) add_line_check(comparison, *gpu, lines);
    std::cout << describe(comparison);
    if (options.heatmap) {
        try {
            HeatMap heat = difference_heatmap_scaled(a.image, b.image);
            save_png(*options.heatmap, heat.image);
            std::cout << "heat map:   " << *options.heatmap << ", " << heat.legend << "\n";
        } catch (const std::exception& error) {
            std::cerr << "phonglab compare: " << error.what() << "\n";
            return kExitBadInput;
        }
    }
    std::cout << (comparison.matches() ? "match" : comparison.both_empty() ? "empty" : "differ") << "\n";
    return comparison.matches() ? kExitOk : kExitFailure;
}

}  // namespace phonglab::cli
