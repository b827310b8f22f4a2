#include "json_pretty.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace phonglab {
namespace {

bool is_scalar_array(const nlohmann::ordered_json& value) {
    return value.is_array() &&
           std::none_of(value.begin(), value.end(),
                        [](const nlohmann::ordered_json& element) { return element.is_structured(); });
}

// 15 significant digits are as many as every double carries through a decimal text and back, so
// the rounding takes away only the noise of the last bit or two of a computed value.
std::string rounded_number(double value) {
    char text[32];
#ifdef __EMSCRIPTEN__  // its libc++ has no floating-point to_chars; %.15g is the same text in the C locale
    int length = std::snprintf(text, sizeof text, "%.15g", value);
    if (length <= 0 || length >= static_cast<int>(sizeof text)) return nlohmann::ordered_json(value).dump();
    return std::string(text, static_cast<std::size_t>(length));
#else
    auto [end, error] = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 15);
    if (error != std::errc()) return nlohmann::ordered_json(value).dump();
    return std::string(text, end);
#endif
}

using Json = nlohmann::ordered_json;

// The element of `kept` (or none) at the place of `value`'s element `key` or `index`.
const Json* kept_member(const Json* kept, const std::string& key) {
    return kept && kept->is_object() && kept->contains(key) ? &(*kept)[key] : nullptr;
}
const Json* kept_element(const Json* kept, std::size_t index) {
    return kept && kept->is_array() && index < kept->size() ? &(*kept)[index] : nullptr;
}

void write_scalar(std::string& out, const Json& value, NumberText numbers, const Json* kept) {
    bool unchanged = kept && *kept == value;
    if (numbers == NumberText::rounded && value.is_number_float() && !unchanged)
        out += rounded_number(value.get<double>());
    else
        out += value.dump();
}

// Like dump(2), but an array of numbers stays on one line: "eye": [0.0, 0.0, 10.0].
void write_pretty(std::string& out, const Json& value, int indent, NumberText numbers, const Json* kept) {
    if (!value.is_structured() || value.empty()) return write_scalar(out, value, numbers, kept);
    const bool scalars = is_scalar_array(value);
    const auto new_line = [&out](int spaces) {
        out += '\n';
        out.append(static_cast<std::size_t>(spaces), ' ');
    };
    out += value.is_object() ? "{" : "[";
    bool first = true;
    std::size_t index = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++index, first = false) {
        out += first ? "" : ",";
        if (!scalars)
            new_line(indent + 2);
        else if (!first)
            out += ' ';
        if (value.is_object()) out += nlohmann::ordered_json(it.key()).dump() + ": ";
        const Json* kept_here = value.is_object() ? kept_member(kept, it.key()) : kept_element(kept, index);
        write_pretty(out, *it, indent + 2, numbers, kept_here);
    }
    if (!scalars) new_line(indent);
    out += value.is_object() ? "}" : "]";
}

}  // namespace

std::string pretty_json(const Json& value, NumberText numbers, const Json* kept) {
    std::string text;
    write_pretty(text, value, 0, numbers, kept);
    return text;
}

}  // namespace phonglab
