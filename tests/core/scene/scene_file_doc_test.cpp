// docs/scene-file.md against the validator: its table names every key of the scene and no other,
// each default is the default scene's, and each stated range is the one parse_scene enforces — its
// ends accepted (where closed), the values just beyond them refused with the key's JSON pointer.
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "catch_compat.h"
#include <nlohmann/json.hpp>

#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_json.h"

namespace {

using nlohmann::json;

struct Row {
    std::string key;  // "/lights/*/diffuse"
    std::string allowed;
    std::string default_text;
};

std::string trimmed(const std::string& text) {
    auto begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
    return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

std::string unquoted(const std::string& cell) {
    std::string text = trimmed(cell);
    if (text.size() >= 2 && text.front() == '`' && text.back() == '`') return text.substr(1, text.size() - 2);
    return text;
}

// The rows of the key table: lines "| `/key` | type | allowed | `default` | meaning |".
std::vector<Row> documented_rows() {
    std::ifstream file(PHONGLAB_DOCS_DIR "/scene-file.md");
    REQUIRE(file.good());
    std::vector<Row> rows;
    for (std::string line; std::getline(file, line);) {
        if (line.rfind("| `/", 0) != 0) continue;
        std::vector<std::string> cells;
        std::stringstream stream(line.substr(1));
        for (std::string cell; std::getline(stream, cell, '|');) cells.push_back(cell);
        INFO(line);
        REQUIRE(cells.size() >= 5);
        rows.push_back({unquoted(cells[0]), trimmed(cells[2]), unquoted(cells[3])});
    }
    return rows;
}

json default_document() {
    return json::parse(phonglab::scene_to_json(phonglab::default_scene()));
}

// Every leaf of the scene's JSON, an array of numbers being one leaf, with light indices as "*".
void collect_keys(const json& value, const std::string& at, std::set<std::string>& keys) {
    if (value.is_object()) {
        for (const auto& item : value.items()) collect_keys(item.value(), at + "/" + item.key(), keys);
    } else if (value.is_array() && !value.empty() && value.front().is_structured()) {
        for (const json& element : value) collect_keys(element, at + "/*", keys);
    } else {
        keys.insert(at);
    }
}

// The key with its "*" as light 1: the second light, so that not only the first is checked.
json::json_pointer pointer_of(const std::string& key, const char* light = "1") {
    auto star = key.find('*');
    return json::json_pointer(star == std::string::npos ? key
                                                        : key.substr(0, star) + light + key.substr(star + 1));
}

// parse_scene's message for the default scene with `value` at `key` (its element `element` for an
// array of three), or "" when it is accepted.
std::string error_with(const std::string& key, std::optional<int> element, const json& value) {
    json document = default_document();
    json::json_pointer at = pointer_of(key);
    if (element) at /= static_cast<std::size_t>(*element);
    document[at] = value;
    try {
        phonglab::parse_scene(document.dump(), "scene.json");
    } catch (const phonglab::SceneError& error) {
        return error.what();
    }
    return "";
}

// "number in [0, 1]", "integer in [3, 1024]", "3 numbers in (0, 1]", "number ≥ 0", "number > 0".
struct Interval {
    bool integer = false, three = false;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;
    bool or_zero = false;  // "0 or number in [a, b]": 0 allowed too, the gap up to a not
};

std::optional<Interval> interval_of(const std::string& allowed) {
    static const std::regex closed(
        R"(^(?:"auto" or |(0) or )?(number|integer|3 numbers) in ([\[(])([-0-9.e+]+), ([-0-9.e+]+)([\])]))");
    static const std::regex lower(R"(^(number|integer) (≥|>) ([-0-9.e+]+))");
    std::smatch m;
    Interval interval;
    if (std::regex_search(allowed, m, closed)) {
        interval.or_zero = m[1].matched;
        interval.integer = m[2] == "integer";
        interval.three = m[2] == "3 numbers";
        interval.lo_open = m[3] == "(";
        interval.lo = std::stod(m[4]);
        interval.hi = std::stod(m[5]);
        interval.hi_open = m[6] == ")";
        return interval;
    }
    if (std::regex_search(allowed, m, lower)) {
        interval.integer = m[1] == "integer";
        interval.lo_open = m[2] == ">";
        interval.lo = std::stod(m[3]);
        return interval;
    }
    return std::nullopt;
}

// The value just beyond an end, outwards.
double beyond(double end, double outwards, bool integer) {
    return integer ? end + outwards : std::nextafter(end, outwards * std::numeric_limits<double>::infinity());
}

void check_end(const Row& row, const Interval& interval, double end, bool open, double outwards) {
    if (!std::isfinite(end)) return;
    std::optional<int> element = interval.three ? std::optional<int>(2) : std::nullopt;
    std::string pointer = pointer_of(row.key).to_string() + (element ? "/2" : "");
    json at_end = interval.integer ? json(static_cast<long long>(end)) : json(end);
    INFO(row.key << " at " << at_end.dump() << " (allowed: " << row.allowed << ")");
    if (open)
        CHECK_THAT(error_with(row.key, element, at_end), Catch::Matchers::ContainsSubstring(pointer + ": "));
    else
        CHECK(error_with(row.key, element, at_end) == "");
    double past = beyond(end, outwards, interval.integer);
    json past_value = interval.integer ? json(static_cast<long long>(past)) : json(past);
    INFO("and just beyond, at " << past_value.dump());
    CHECK_THAT(error_with(row.key, element, past_value), Catch::Matchers::ContainsSubstring(pointer + ": "));
}

}  // namespace

TEST_CASE("docs/scene-file.md names every key of the scene, and only those") {
    std::set<std::string> scene_keys, documented;
    collect_keys(default_document(), "", scene_keys);
    for (const Row& row : documented_rows()) {
        INFO(row.key);
        CHECK(documented.insert(row.key).second);  // each key once
    }
    for (const std::string& key : scene_keys) {
        INFO("in the scene, missing from docs/scene-file.md: " << key);
        CHECK(documented.count(key) == 1);
    }
    for (const std::string& key : documented) {
        INFO("in docs/scene-file.md, not a key of the scene: " << key);
        CHECK(scene_keys.count(key) == 1);
    }
}

TEST_CASE("docs/scene-file.md gives the default scene's defaults (a file's lights start as its first)") {
    const json defaults = default_document();
    for (const Row& row : documented_rows()) {
        const json::json_pointer key = pointer_of(row.key, "0");
        INFO(row.key << ": documented " << row.default_text);
        REQUIRE(defaults.contains(key));
        CHECK(json::parse(row.default_text) == defaults.at(key));
    }
}

TEST_CASE("docs/scene-file.md's ranges, names and booleans are the ones the validator enforces") {
    int intervals = 0, enumerations = 0;
    for (const Row& row : documented_rows()) {
        INFO(row.key << ": " << row.allowed);
        const std::string pointer = pointer_of(row.key).to_string();
        if (std::optional<Interval> interval = interval_of(row.allowed)) {
            ++intervals;
            check_end(row, *interval, interval->lo, interval->lo_open, -1.0);
            if (interval->or_zero) CHECK(error_with(row.key, std::nullopt, 0.0) == "");
            check_end(row, *interval, interval->hi, interval->hi_open, +1.0);
        } else if (row.allowed.rfind("one of ", 0) == 0) {
            ++enumerations;
            static const std::regex quoted("\"([^\"]+)\"");
            int names = 0;
            for (std::sregex_iterator it(row.allowed.begin(), row.allowed.end(), quoted), end; it != end;
                 ++it, ++names)
                CHECK(error_with(row.key, std::nullopt, (*it)[1].str()) == "");
            CHECK(names >= 2);
            CHECK_THAT(error_with(row.key, std::nullopt, "no-such-name"), Catch::Matchers::ContainsSubstring(pointer + ": "));
        } else if (row.allowed == "true or false") {
            CHECK(error_with(row.key, std::nullopt, true) == "");
            CHECK(error_with(row.key, std::nullopt, false) == "");
            CHECK_THAT(error_with(row.key, std::nullopt, "yes"), Catch::Matchers::ContainsSubstring(pointer + ": "));
        }
    }
    // The parse above must have understood the table: most rows state a checkable rule.
    CHECK(intervals >= 15);
    CHECK(enumerations == 5);
}
