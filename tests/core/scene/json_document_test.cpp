// The JSON reader under the scene file: a document built as nlohmann's parser reads it, with the
// pointer of a repeated key, of a number too large for a double and of nesting past the limit, the
// line and column of a syntax error, and json_preview's cut of a long value.
#include "catch_compat.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "json_document.h"
#include "phonglab/core/scene/scene_error.h"
#include "scene_check.h"
#include "test_files.h"

using namespace phonglab;
using phonglab::test::error_of;
using Catch::Matchers::StartsWith;

namespace {

// The problem the document's reading throws, or a marker that fails every comparison with a real one.
scene_check::Problem problem_of(const std::string& text) {
    try {
        parse_json_document(text, "doc.json");
    } catch (const scene_check::Problem& problem) {
        return problem;
    }
    return {"(none)", "(no problem)"};
}

// The SceneError's message for text that is not JSON, or "(no error)".
std::string syntax_error_of(const std::string& text) {
    try {
        parse_json_document(text, "doc.json");
    } catch (const SceneError& error) {
        return error.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("parse_json_document builds the same document as nlohmann's parse", "[json_document]") {
    const std::string text = R"({"b": [1, -2, 3.5, 18446744073709551615, true, null], "a": {"s": "é\n", "e": {}}})";
    const nlohmann::json document = parse_json_document(text, "doc.json");
    CHECK(document == nlohmann::json::parse(text));
    CHECK(document["b"][3].is_number_unsigned());  // the largest unsigned 64-bit integer stays an integer
    CHECK(document["a"]["s"] == "é\n");
    CHECK(parse_json_document("[]", "doc.json") == nlohmann::json::array());
    CHECK(parse_json_document("  7 ", "doc.json") == 7);  // any JSON value is a document
}

TEST_CASE("parse_json_document names the pointer of a repeated key and of a number beyond a double",
          "[json_document]") {
    // nlohmann's own parse keeps the last of two equal keys and says nothing; the scene reader refuses.
    scene_check::Problem repeated = problem_of(R"({"lights": [{}, {"orbit": {}, "orbit": {}}]})");
    CHECK(repeated.pointer == "/lights/1/orbit");
    CHECK(repeated.message == "duplicate key");
    CHECK(problem_of(R"({"a": 1, "a": 1})").pointer == "/a");  // the same value repeated is still refused
    // An array's pointer is the index of the element being read.
    scene_check::Problem overflow = problem_of(R"({"eye": [0, 1, 1e999]})");
    CHECK(overflow.pointer == "/eye/2");
    CHECK(overflow.message == "1e999 is not a finite number");
    CHECK(problem_of("-1e400").pointer == "/");  // the document itself
    CHECK(problem_of("-1e400").message == "-1e400 is not a finite number");
}

TEST_CASE("parse_json_document allows 64 levels of nesting and refuses the 65th at its pointer",
          "[json_document]") {
    const std::string at_limit = std::string(64, '[') + std::string(64, ']');
    CHECK(parse_json_document(at_limit, "doc.json").is_array());
    // The 65th '[' opens inside 64 arrays, each at index 0 of the one around it.
    scene_check::Problem deep = problem_of(std::string(65, '[') + std::string(65, ']'));
    std::string pointer;
    for (int level = 0; level < 64; ++level) pointer += "/0";
    CHECK(deep.pointer == pointer);
    CHECK(deep.message == "nested deeper than 64 levels");
}

TEST_CASE("parse_json_document gives a syntax error's line and column counted in characters", "[json_document]") {
    // The 'x' is on line 2 at column 8: two spaces, "a" with its quotes, ':' and a space before it.
    CHECK_THAT(syntax_error_of("{\n  \"a\": x}"), StartsWith("doc.json: syntax error at line 2, column 8: "));
    CHECK_THAT(syntax_error_of(""), StartsWith("doc.json: syntax error at line 1, column 1: "));
    // "é" is two bytes and one column: the '}' that should be a value is at column 8 of line 1.
    CHECK_THAT(syntax_error_of("{\"\u00e9\u00e9\": }"), StartsWith("doc.json: syntax error at line 1, column 8: "));
    // The source given is the one named.
    CHECK_THROWS_WITH(parse_json_document("{", "other.json"), StartsWith("other.json: syntax error at line 1, column 2: "));
}

TEST_CASE("json_preview keeps a short value whole and cuts a long one between characters", "[json_document]") {
    CHECK(json_preview(nlohmann::json{1, 2}) == "[1,2]");
    const nlohmann::json sixty = std::string(58, 'a');  // 58 letters and 2 quotes: 60, kept whole
    CHECK(json_preview(sixty) == sixty.dump());
    const nlohmann::json sixty_one = std::string(59, 'a');  // 61: the first 57 characters and "..."
    std::string cut_letters = "\"";  // built piece by piece: "\"" + std::string&& trips GCC 12's false -Wrestrict
    cut_letters.append(56, 'a').append("...");
    CHECK(json_preview(sixty_one) == cut_letters);
    // An "é" on bytes 56 and 57 would be split by a cut at byte 57: the cut moves before it.
    const nlohmann::json accented = std::string(55, 'a') + "\u00e9" + std::string(10, 'b');
    std::string cut_before_accent = "\"";
    cut_before_accent.append(55, 'a').append("...");
    CHECK(json_preview(accented) == cut_before_accent);
}

TEST_CASE("a syntax error gives the file with its line and column before the parser's own reason", "[scene]") {
    // The reason is nlohmann-json's own wording, which changes between its releases: what is checked
    // is phonglab's part, the exact prefix, and that the parser's own prefix and position are gone.
    struct Case {
        const char* json;
        const char* prefix;
    };
    const Case cases[] = {
        {R"({"camera": })", "scene.json: syntax error at line 1, column 12: "},
        {"{\n  \"object\": {\"shape\": \"egg\",}\n}", "scene.json: syntax error at line 2, column 29: "},
        {"", "scene.json: syntax error at line 1, column 1: "},
        {R"({"background": [0, 0, 0])", "scene.json: syntax error at line 1, column 25: "},
        {"{} x", "scene.json: syntax error at line 1, column 4: "},
        // NaN is not JSON at all: a syntax error, not a number out of range.
        {R"({"material": {"shininess": NaN}})", "scene.json: syntax error at line 1, column 28: "},
        // Columns count characters, not bytes: each "é" is two bytes.
        {"{\"\u00e9\": 1,\n \"\u00e9\u00e9\": ]}", "scene.json: syntax error at line 2, column 8: "},
    };
    for (const Case& c : cases) {
        INFO("input: " << c.json);
        const std::string message = error_of(c.json);
        CHECK_THAT(message, Catch::Matchers::StartsWith(c.prefix));
        const std::string reason = message.substr(std::min(message.size(), std::strlen(c.prefix)));
        CHECK(reason.size() > 10);
        CHECK(reason.find("json.exception") == std::string::npos);
        CHECK(reason.find("parse error") == std::string::npos);
        CHECK(reason.find("line ") == std::string::npos);
        CHECK(!reason.starts_with("syntax error"));
    }
}

TEST_CASE("a long value is shown cut short, and deep nesting is refused without recursion", "[scene]") {
    const std::string long_name(500, 'x');
    const std::string message = error_of(R"({"background": ")" + long_name + "\"}");
    INFO(message);
    CHECK(message.size() < 200);
    CHECK(message.ends_with("... is not an array of 3 numbers"));

    // 200 000 levels would overflow the stack of any recursive walk; the depth limit stops at 64.
    const std::string deep = R"({"lights": )" + std::string(200000, '[') + std::string(200000, ']') + "}";
    CHECK(error_of(deep).find("nested deeper than 64 levels") != std::string::npos);
}
