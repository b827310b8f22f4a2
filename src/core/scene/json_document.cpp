// nlohmann's SAX parser feeding a document builder that knows where in the document it is: plain
// json::parse() reports a number that overflows a double (1e999) without saying where, and keeps the
// last of two equal keys without a word.
#include "json_document.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "phonglab/core/scene/scene_error.h"
#include "scene_check.h"

namespace phonglab {
namespace {

using nlohmann::json;
using scene_check::Pointer;
using scene_check::Problem;

class DocumentBuilder final : public nlohmann::json_sax<json> {
public:
    explicit DocumentBuilder(json& document) : document_(document) {}

    std::optional<Problem> problem;  // a problem with a pointer, found while building
    std::optional<std::size_t> syntax_error_byte;
    std::string syntax_error_reason;

    bool null() override { return add(nullptr); }
    bool boolean(bool value) override { return add(value); }
    bool number_integer(number_integer_t value) override { return add(value); }
    bool number_unsigned(number_unsigned_t value) override { return add(value); }
    bool number_float(number_float_t value, const string_t&) override { return add(value); }
    bool string(string_t& value) override { return add(std::move(value)); }
    bool binary(binary_t&) override { return false; }  // only binary formats have these
    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& name) override {
        Level& level = levels_.back();
        level.key = std::move(name);
        if (level.container->contains(level.key)) return report("duplicate key");
        return true;
    }

    bool parse_error(std::size_t byte, const std::string& token, const json::exception& error) override {
        if (error.id == 406) return report(token + " is not a finite number");  // "number overflow parsing"
        syntax_error_byte = byte;
        syntax_error_reason = error.what();
        return false;
    }

private:
    struct Level {
        json* container;
        std::string key;  // objects: the key of the value being read
    };
    json& document_;  // the caller's: the builder is a cursor into it
    std::vector<Level> levels_;

    // Where the next value goes; in an object, key() has checked that the key is new.
    json* slot() {
        if (levels_.empty()) return &document_;
        json& container = *levels_.back().container;
        if (container.is_array()) return &container.emplace_back();
        return &container[levels_.back().key];
    }

    bool add(json value) {
        *slot() = std::move(value);
        return true;
    }

    bool open(json empty) {
        if (levels_.size() >= kMaxJsonDepth)
            return report("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        json* container = slot();
        *container = std::move(empty);
        levels_.push_back({container, {}});
        return true;
    }

    bool close() {
        levels_.pop_back();
        return true;
    }

    // The pointer of the value being read: in an array, the next index (or the last, for a container
    // still open below it); in an object, the current key.
    Pointer here() const {
        Pointer at;
        for (std::size_t i = 0; i < levels_.size(); ++i) {
            const json& container = *levels_[i].container;
            bool innermost = i + 1 == levels_.size();
            if (container.is_array())
                at = at / (container.size() - (innermost ? 0 : 1));
            else
                at = at / levels_[i].key;
        }
        return at;
    }

    bool report(std::string message) {
        problem = Problem{here().shown(), std::move(message)};
        return false;
    }
};

// nlohmann's byte count is of the bytes read, the offending one included; lines and columns count
// from 1, columns in UTF-8 characters.
std::string line_and_column(std::string_view text, std::size_t bytes_read) {
    std::size_t offset = std::min(bytes_read > 0 ? bytes_read - 1 : 0, text.size());
    // The newline before the offset, if any: at offset 0 there is none (rfind(c, npos) would search
    // the whole text and find one after it).
    std::size_t newline = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
    std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
    auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(line_start), '\n');
    auto column = 1 + std::count_if(text.begin() + static_cast<std::ptrdiff_t>(line_start),
                                    text.begin() + static_cast<std::ptrdiff_t>(offset),
                                    [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error while parsing
// value - invalid literal; ..." → "while parsing value - invalid literal; ...": our message says
// "syntax error at line L, column C" itself.
std::string syntax_reason(const std::string& what) {
    std::size_t column = what.find("column ");
    std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
    std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    constexpr std::string_view kPrefix = "syntax error ";
    return reason.starts_with(kPrefix) ? reason.substr(kPrefix.size()) : reason;
}

}  // namespace

json parse_json_document(std::string_view text, std::string_view source) {
    json document;
    DocumentBuilder builder(document);
    if (json::sax_parse(text.begin(), text.end(), &builder)) return document;
    if (builder.problem) throw *builder.problem;
    if (builder.syntax_error_byte)
        throw SceneError(std::string(source) + ": syntax error at " +
                         line_and_column(text, *builder.syntax_error_byte) + ": " +
                         scene_check::printable(syntax_reason(builder.syntax_error_reason)));
    throw SceneError(std::string(source) + ": cannot be read as JSON");  // a handler refused; none does
}

std::string json_preview(const json& value) {
    constexpr std::size_t kMaxChars = 60;
    std::string text = value.dump();
    if (text.size() <= kMaxChars) return text;
    std::size_t cut = kMaxChars - 3;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut;  // not inside a character
    return text.substr(0, cut) + "...";
}

}  // namespace phonglab
