// The fuzzer's corpus replayed in the ordinary suite (every seed and every finding keeps the fuzzer's
// property), and each finding spelled out with the message it now gets.
#include <filesystem>
#include <string>

#include "catch_compat.h"

#include "phonglab/core/scene/scene_json.h"
#include "../core/test_files.h"
#include "scene_round_trip.h"

using namespace phonglab;
using phonglab::test::error_of;

namespace {

const std::filesystem::path kCorpusDir = PHONGLAB_FUZZ_CORPUS_DIR;

}  // namespace

TEST_CASE("every file of the fuzz corpus keeps the fuzzer's property", "[fuzz]") {
    int files = 0, findings = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpusDir)) {
        INFO(entry.path());
        CHECK(fuzz::scene_round_trip_problem(test::read_bytes(entry.path())) == "");
        ++files;
        findings += entry.path().filename().string().starts_with("finding-");
    }
    CHECK(files >= 70);  // the scenes and the bad-input table, not an empty directory
    CHECK(findings >= 1);
}

TEST_CASE("the property holds for scenes that load and fails for a message that breaks its line", "[fuzz]") {
    CHECK(fuzz::scene_round_trip_problem("{}") == "");
    CHECK(fuzz::scene_round_trip_problem(R"({"lights": []})") == "");
    CHECK(fuzz::scene_round_trip_problem(R"({"lights": 5})") == "");  // refused, with a good message
    CHECK(fuzz::message_problem("fuzz.json: /a: fine") == "");
    CHECK(fuzz::message_problem("fuzz.json: /a\nb: two lines") ==
          "the message holds the control character U+000A (shown as ?): fuzz.json: /a?b: two lines");
    CHECK(fuzz::message_problem("fuzz.json: \x1b[2J")
              .starts_with("the message holds the control character U+001B"));
    CHECK(fuzz::message_problem("fuzz.json: \xc2\x9b")
              .starts_with("the message holds the control character U+009B"));
    CHECK(fuzz::message_problem("/a: no source") ==
          "the message does not start with the source: /a: no source");
}

// Finding 1 (finding-del-in-key.json): JSON lets a string hold DEL (0x7f) as it is, and an unknown
// key went into the message unchanged; a \u001b from the file would have reached the terminal as ESC.
TEST_CASE("fuzz finding: control characters in a key or a value are escaped in the message", "[fuzz]") {
    CHECK(error_of("{\"lights\": [{\"a\x7f"
                   "b\": 1}]}") ==
          "scene.json: /lights/0/a\\u007fb: unknown key (allowed: ambient, diffuse, specular, orbit, "
          "attenuation)");
    CHECK(
        error_of(R"({"\u001b[31mred": 1})") ==
        "scene.json: /\\u001b[31mred: unknown key (allowed: camera, background, object, material, lighting, "
        "lights, overlays, samples)");
    CHECK(error_of(R"({"lighting": {"model": "\u0085"}})") ==  // NEL, a C1 control, in UTF-8
          "scene.json: /lighting/model: \"\\u0085\" is not one of \"phong\", \"fixed-function\"");
    CHECK(error_of("{\"lighting\": {\"model\": \"\x7f\"}}") ==
          "scene.json: /lighting/model: \"\\u007f\" is not one of \"phong\", \"fixed-function\"");
    CHECK(error_of("{\"a\": \x7f}").find("\x7f") == std::string::npos);  // a syntax error's "last read"
}

// Finding 2 (finding-newline-after-first-byte.json): a syntax error at the first byte of a text with
// a newline after it had line_and_column look for the line's start in the whole text, find that
// newline, and count columns from past the error to before it: a read past the end of the text.
TEST_CASE("fuzz finding: a syntax error at the first byte, with lines after it, is at line 1, column 1",
          "[fuzz]") {
    CHECK(error_of("x\n").starts_with("scene.json: syntax error at line 1, column 1: "));
    CHECK(error_of("e\"e\n{}\n").starts_with("scene.json: syntax error at line 1, column 1: "));
    CHECK(error_of("\n\nx\n").starts_with("scene.json: syntax error at line 3, column 1: "));
}
