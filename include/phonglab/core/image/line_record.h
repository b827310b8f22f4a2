// The conformant level's lines judged as lines (docs/image-match.md#lines-judged-as-lines): what the
// reference records of each line it draws, that record as text in its own PNG chunk of the
// conformant ties file, and the check of a GPU image's fragments of each line against GL's rules.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/image_compare.h"

namespace phonglab {

// One line as the reference draws it at one sample, in image coordinates (x right, y down from the
// top row). Its ideal fragments, the diamond-exit rule's as llvmpipe approximates it, lie one per
// major position (a column of an x-major line, a row of a y-major one) from `first` to last().
struct LineRecord {
    int index = 0;  // among the lines the reference draws, in its order (normal lines, then markers)
    bool x_major = true;
    int first = 0;           // the major coordinate of the first ideal fragment
    std::vector<int> minor;  // the ideal fragment's minor coordinate at first, first + 1, ...
    std::array<std::uint8_t, 4> colour{};
    // For major positions first − 2 … last() + 2: whether the line can be told apart there (every
    // pixel of its reach there is in the image, in no other line's reach, surely in front of what is
    // drawn, and over outcomes far from its colour), so that its fragments there can be counted.
    std::vector<bool> clear;
    // How far GL's diamond-exit rule, for the line's ends as the reference has them and as a GPU's
    // float vertex stage may put them (kLineTieDistance apart), puts its first and its last fragment
    // from the ideal ones, in positions: each end's run may start or end that much farther off.
    std::array<int, 2> slack{};

    int last() const { return first + static_cast<int>(minor.size()) - 1; }
    // The ideal fragment at major position u (first ≤ u ≤ last()), as (x, y).
    std::array<int, 2> ideal(int u) const;
    std::string ends() const;  // "(x0, y0) to (x1, y1)": its first and last ideal fragment
};

// The line's reach at major position u: at first − 1 … last() + 1 the pixels it may draw there by
// GL's latitude, those within one pixel in x and in y of an ideal fragment at u − 1, u or u + 1; at
// first − 2 and last() + 2, where it may draw nothing, the five pixels across its extension (a line
// drawn too long shows there). Calls visit(x, y) for each, inside the image or not.
void for_each_reach_pixel(const LineRecord& line, int u, const std::function<void(int, int)>& visit);

// How near a GPU pixel must be to a line's colour (each channel, alpha too) to be its fragment, and
// how far every other outcome of a clear pixel must lie from that colour.
inline constexpr int kLineColourTolerance = 5;
inline constexpr int kLineColourSeparation = 2 * kLineColourTolerance + 1;

// The records of one image, bound to it as its ties file is (image_compare_ties.h): its size and
// fingerprint. Kept in a tEXt chunk "phonglab-lines" of the conformant ties file.
struct LineRecords {
    int width = 0, height = 0;
    std::uint64_t fingerprint = 0;
    std::vector<LineRecord> lines;
};
inline constexpr std::string_view kLinesKeyword = "phonglab-lines";

std::string encode_line_records(const LineRecords& records);
// The PNG with the records of `image`'s lines in their chunk; the PNG itself where there are none.
std::string with_line_records(std::string png, const Image& image, const std::vector<LineRecord>& lines);
// Throws std::invalid_argument naming `name` and what is wrong, for any text encode_line_records
// cannot have written (or with a line outside the image).
LineRecords decode_line_records(std::string_view text, const std::string& name);
// The PNG's "phonglab-lines" chunk decoded, or nullopt where it has none; throws as decode does and
// as find_png_text does for a broken PNG.
std::optional<LineRecords> find_line_records(std::string_view png, const std::string& name);

// The GPU image's fragments of each line against GL's rules (OpenGL 4.6 §14.5.1): on the clear
// positions, at most one fragment per major position (two where the line is within a pixel of the
// diagonal, whose major axis a float slope may decide either way), and the occupied ones exactly
// those of one run that starts within one of the first ideal fragment, ends within one of the
// last, and numbers the ideal count ± 1.
struct LineCheck {
    std::size_t judged = 0;              // lines with a clear position among their ideal ones
    std::size_t failed = 0;
    std::vector<std::string> failures;   // the first few: the line, its ends, and why
};
LineCheck check_lines(const Image& gpu, const std::vector<LineRecord>& lines);

// check_lines into the comparison's line check (image_compare.h), which its verdict then includes.
void add_line_check(Comparison& comparison, const Image& gpu, const std::vector<LineRecord>& lines);

}  // namespace phonglab
