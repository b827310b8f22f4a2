// compare's readers on one file: load_png, the drawn-by record, load_ties_png with ties_belong_to and
// resolve_ties, and the line record with check_lines, each refusing with a message that names the file.
#include "compare_inputs.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <unistd.h>

#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/image/png_text.h"

namespace phonglab::fuzz {
namespace {

bool has_control(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        auto byte = static_cast<unsigned char>(text[i]);
        if (byte < 0x20 || byte == 0x7f) return true;
        if (byte == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
            static_cast<unsigned char>(text[i + 1]) <= 0x9f)
            return true;
    }
    return false;
}

// Runs `read`; a refusal must be a std::exception naming the file first, one line without control
// characters. Returns the problem, or empty (read or refused as it should be).
std::string refused_well(const std::string& what, const std::string& name, const std::function<void()>& read) {
    try {
        read();
    } catch (const std::exception& error) {
        std::string message = error.what();
        if (!message.starts_with(name + ": ")) return what + "'s message does not start with the file: " + message;
        if (has_control(message)) return what + "'s message holds a control character: " + message;
    } catch (...) {
        return what + " threw something other than a std::exception";
    }
    return {};
}

// The line record read back from its own text reads the same.
std::string round_trip_problem(const LineRecords& records) {
    LineRecords again = decode_line_records(encode_line_records(records), "again");
    if (again.width != records.width || again.height != records.height || again.fingerprint != records.fingerprint ||
        again.lines.size() != records.lines.size())
        return "the line record does not read back the same";
    for (std::size_t i = 0; i < records.lines.size(); ++i)
        if (again.lines[i].minor != records.lines[i].minor || again.lines[i].clear != records.lines[i].clear ||
            again.lines[i].index != records.lines[i].index || again.lines[i].colour != records.lines[i].colour)
            return "line record " + std::to_string(i + 1) + " does not read back the same";
    return {};
}

// The pixel count the PNG header (IHDR, the first chunk) claims; 0 where there is none.
unsigned long long claimed_pixels(std::string_view bytes) {
    if (bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") return 0;
    auto u32 = [&](std::size_t at) {
        unsigned long long v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    return u32(16) * u32(20);
}

std::string read_all(const std::string& name, std::string_view bytes, bool decode) {
    std::optional<Image> image;
    std::optional<TiesFile> ties;
    std::optional<LineRecords> lines;
    std::string problem = refused_well("load_png", name, [&] {
        if (decode) image = load_png(name);
    });
    if (problem.empty())
        problem = refused_well("the drawn-by record", name, [&] {
            if (auto text = find_png_text(bytes, kDrawnByKeyword, name)) decode_drawn_by(*text);
        });
    if (problem.empty())
        problem = refused_well("the ties file", name, [&] {
            if (decode) ties = load_ties_png(name);
            else decode_ties_png(bytes, name);
        });
    if (problem.empty()) problem = refused_well("the line record", name, [&] { lines = find_line_records(bytes, name); });
    if (!problem.empty()) return problem;
    if (image && ties) {
        std::string why;
        if (ties_belong_to(*ties, *image, &why)) resolve_ties(*image, *image, ties->layers);
    }
    if (!lines) return {};
    if (image && image->width == lines->width && image->height == lines->height) check_lines(*image, lines->lines);
    return round_trip_problem(*lines);
}

}  // namespace

std::string compare_inputs_problem(std::string_view bytes, bool decode_huge) {
    const std::string name = (std::filesystem::temp_directory_path() /
                              ("phonglab-compare-fuzz-" + std::to_string(::getpid()) + ".png")).string();
    {
        std::ofstream file(name, std::ios::binary | std::ios::trunc);
        file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!file) return "cannot write " + name;
    }
    std::string problem = read_all(name, bytes, decode_huge || claimed_pixels(bytes) <= kLargestFuzzedPixels);
    std::error_code ignored;
    std::filesystem::remove(name, ignored);
    return problem;
}

}  // namespace phonglab::fuzz
