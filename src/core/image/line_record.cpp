// The reference's record of its lines as text: a header that binds it to one image, then one line of
// text per line drawn: "INDEX x|y FIRST MINOR0 RRGGBBAA STEPS CLEAR SLACK0 SLACK1", its minor
// coordinate's steps along the line as - = + (a line of one fragment: "."), its clear positions as 0
// and 1, and the slack of its two ends.
#include "phonglab/core/image/line_record.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cinttypes>
#include <cstdio>
#include <stdexcept>

#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/png_text.h"

namespace phonglab {
namespace {

constexpr int kLargestSide = 16384;  // render's largest size

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    for (std::size_t at = 0;;) {
        std::size_t next = text.find(separator, at);
        parts.push_back(text.substr(at, next == std::string_view::npos ? next : next - at));
        if (next == std::string_view::npos) return parts;
        at = next + 1;
    }
}

// A whole token as a number (base 10 or 16), or nullopt.
template <class Number>
std::optional<Number> number(std::string_view token, int base = 10) {
    Number value{};
    auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value, base);
    if (error != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
    return value;
}

// One record's line of text; throws std::invalid_argument with what is wrong.
LineRecord decode_record(std::string_view text, int width, int height) {
    std::vector<std::string_view> field = split(text, ' ');
    constexpr const char* kForm = "not INDEX x|y FIRST MINOR0 RRGGBBAA STEPS CLEAR SLACK0 SLACK1";
    if (field.size() != 9) throw std::invalid_argument(kForm);
    LineRecord line;
    std::optional<int> index = number<int>(field[0]), first = number<int>(field[2]), minor0 = number<int>(field[3]);
    std::optional<std::uint32_t> colour = field[4].size() == 8 ? number<std::uint32_t>(field[4], 16) : std::nullopt;
    std::optional<int> slack0 = number<int>(field[7]), slack1 = number<int>(field[8]);
    if (!index || *index < 0 || (field[1] != "x" && field[1] != "y") || !first || !minor0 || !colour || !slack0 ||
        !slack1 || *slack0 < 0 || *slack1 < 0 || *slack0 > kLargestSide || *slack1 > kLargestSide)
        throw std::invalid_argument(kForm);
    line.slack = {*slack0, *slack1};
    line.index = *index;
    line.x_major = field[1] == "x";
    line.first = *first;
    for (int c = 0; c < 4; ++c) line.colour[c] = static_cast<std::uint8_t>((*colour >> (24 - 8 * c)) & 0xffu);
    const int major_extent = line.x_major ? width : height, minor_extent = line.x_major ? height : width;
    std::string_view steps = field[5] == "." ? std::string_view{} : field[5];
    if (field[5].empty() || line.first < 0 || steps.size() >= static_cast<std::size_t>(major_extent - line.first))
        throw std::invalid_argument("its fragments run outside the image");
    line.minor.push_back(*minor0);
    for (char step : steps) {
        if (step != '-' && step != '=' && step != '+') throw std::invalid_argument("a step is not - = +");
        line.minor.push_back(line.minor.back() + (step == '+') - (step == '-'));
    }
    if (std::any_of(line.minor.begin(), line.minor.end(), [&](int m) { return m < 0 || m >= minor_extent; }))
        throw std::invalid_argument("its fragments run outside the image");
    if (field[6].size() != line.minor.size() + 4 || field[6].find_first_not_of("01") != std::string_view::npos)
        throw std::invalid_argument("its clear positions are not one 0 or 1 each for FIRST - 2 ... LAST + 2");
    for (char c : field[6]) line.clear.push_back(c == '1');
    return line;
}

}  // namespace

std::array<int, 2> LineRecord::ideal(int u) const {
    int m = minor[static_cast<std::size_t>(u - first)];
    return x_major ? std::array{u, m} : std::array{m, u};
}

std::string LineRecord::ends() const {
    auto [x0, y0] = ideal(first);
    auto [x1, y1] = ideal(last());
    char text[64];
    std::snprintf(text, sizeof text, "(%d, %d) to (%d, %d)", x0, y0, x1, y1);
    return text;
}

void for_each_reach_pixel(const LineRecord& line, int u, const std::function<void(int, int)>& visit) {
    if (u == line.first - 2 || u == line.last() + 2) {
        int end = u < line.first ? line.first : line.last(), span = line.last() - line.first;
        int rise = line.minor.back() - line.minor.front();
        int m = line.minor[static_cast<std::size_t>(end - line.first)] +
                (span == 0 ? 0 : static_cast<int>(std::lround(2.0 * rise / span)) * (u < line.first ? -1 : 1));
        for (int k = m - 2; k <= m + 2; ++k) line.x_major ? visit(u, k) : visit(k, u);
        return;
    }
    int lo = 0, hi = -1;
    for (int v = std::max(u - 1, line.first); v <= std::min(u + 1, line.last()); ++v) {
        int m = line.minor[static_cast<std::size_t>(v - line.first)];
        lo = hi < lo ? m : std::min(lo, m);
        hi = std::max(hi, m);
    }
    if (hi < lo) return;  // u lies more than one position beyond the line's ends
    for (int m = lo - 1; m <= hi + 1; ++m) line.x_major ? visit(u, m) : visit(m, u);
}

std::string encode_line_records(const LineRecords& records) {
    char header[96];
    std::snprintf(header, sizeof header, "of=%dx%d fnv1a64=%016" PRIx64 " lines=%zu\n", records.width,
                  records.height, records.fingerprint, records.lines.size());
    std::string text = header;
    for (const LineRecord& line : records.lines) {
        char start[96];
        std::snprintf(start, sizeof start, "%d %c %d %d %02x%02x%02x%02x ", line.index, line.x_major ? 'x' : 'y',
                      line.first, line.minor.front(), line.colour[0], line.colour[1], line.colour[2], line.colour[3]);
        text += start;
        for (std::size_t k = 1; k < line.minor.size(); ++k)
            text += line.minor[k] > line.minor[k - 1] ? '+' : line.minor[k] < line.minor[k - 1] ? '-' : '=';
        if (line.minor.size() == 1) text += '.';
        text += ' ';
        for (bool clear : line.clear) text += clear ? '1' : '0';
        text += ' ' + std::to_string(line.slack[0]) + ' ' + std::to_string(line.slack[1]) + '\n';
    }
    return text;
}

LineRecords decode_line_records(std::string_view text, const std::string& name) {
    LineRecords records;
    std::vector<std::string_view> rows = split(text, '\n');
    std::size_t count = 0;
    int consumed = 0;
    const std::string header(rows.front());
    if (std::sscanf(header.c_str(), "of=%dx%d fnv1a64=%16" SCNx64 " lines=%zu%n", &records.width, &records.height,
                    &records.fingerprint, &count, &consumed) != 4 ||
        static_cast<std::size_t>(consumed) != header.size() || records.width < 1 || records.height < 1 ||
        records.width > kLargestSide || records.height > kLargestSide)
        throw std::invalid_argument(name + ": its line record's header is not of=WxH fnv1a64=HEX lines=N (sides 1 to " +
                                    std::to_string(kLargestSide) + ")");
    if (rows.back().empty()) rows.pop_back();  // the last record's newline
    if (rows.size() - 1 != count)
        throw std::invalid_argument(name + ": its line record promises " + std::to_string(count) + " lines and holds " +
                                    std::to_string(rows.size() - 1));
    for (std::size_t k = 1; k < rows.size(); ++k) {
        try {
            records.lines.push_back(decode_record(rows[k], records.width, records.height));
        } catch (const std::invalid_argument& error) {
            throw std::invalid_argument(name + ": line record " + std::to_string(k) + ": " + error.what());
        }
    }
    return records;
}

std::string with_line_records(std::string png, const Image& image, const std::vector<LineRecord>& lines) {
    if (lines.empty()) return png;
    return add_png_text(std::move(png), kLinesKeyword,
                        encode_line_records({image.width, image.height, image_fingerprint(image), lines}));
}

std::optional<LineRecords> find_line_records(std::string_view png, const std::string& name) {
    std::optional<std::string> text = find_png_text(png, kLinesKeyword, name);
    if (!text) return std::nullopt;
    return decode_line_records(*text, name);
}

}  // namespace phonglab
