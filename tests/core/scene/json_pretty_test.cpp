// The scene files' JSON layout: objects and arrays of structures indented by two, an array of
// scalars on one line, empty containers as "{}" and "[]", and the rounded number text that keeps
// a computed value's last-bit noise out of a saved file.
#include "catch_compat.h"

#include <string>

#include <nlohmann/json.hpp>

#include "json_pretty.h"

using namespace phonglab;
using nlohmann::ordered_json;

TEST_CASE("pretty_json indents objects by two and keeps an array of numbers on one line", "[json_pretty]") {
    // Written out by hand: each key on its own line two spaces in, the array's numbers after ", ",
    // and the keys in the order they were inserted (an ordered_json keeps it).
    ordered_json value = {{"name", "egg"}, {"eye", {0.0, 0.0, 10.0}}, {"on", true}};
    CHECK(pretty_json(value) ==
          "{\n"
          "  \"name\": \"egg\",\n"
          "  \"eye\": [0.0, 0.0, 10.0],\n"
          "  \"on\": true\n"
          "}");
}

TEST_CASE("pretty_json puts each structured element of an array on its own line", "[json_pretty]") {
    // An array that holds an object is not an array of scalars: it breaks over lines, and the
    // object inside is indented by two more.
    ordered_json value = {{"lights", ordered_json::array({{{"position", {1, 2, 3}}}, {{"on", false}}})}};
    CHECK(pretty_json(value) ==
          "{\n"
          "  \"lights\": [\n"
          "    {\n"
          "      \"position\": [1, 2, 3]\n"
          "    },\n"
          "    {\n"
          "      \"on\": false\n"
          "    }\n"
          "  ]\n"
          "}");
    // An array of arrays breaks over lines too, each inner array of numbers on one line.
    CHECK(pretty_json(ordered_json::array({{1, 2}, {3}})) == "[\n  [1, 2],\n  [3]\n]");
}

TEST_CASE("pretty_json writes scalars empty containers and mixed scalar arrays as dump does", "[json_pretty]") {
    CHECK(pretty_json(ordered_json::object()) == "{}");
    CHECK(pretty_json(ordered_json::array()) == "[]");
    CHECK(pretty_json({{"empty", ordered_json::object()}}) == "{\n  \"empty\": {}\n}");
    CHECK(pretty_json(ordered_json(42)) == "42");
    CHECK(pretty_json(ordered_json("a \"quoted\" word")) == "\"a \\\"quoted\\\" word\"");
    CHECK(pretty_json(ordered_json(nullptr)) == "null");
    // Strings, booleans and null are scalars as numbers are: the array stays on one line.
    CHECK(pretty_json(ordered_json::array({"a", true, nullptr, 1.5})) == "[\"a\", true, null, 1.5]");
    // A key needing escapes is written as JSON writes a string.
    CHECK(pretty_json({{"tab\there", 1}}) == "{\n  \"tab\\there\": 1\n}");
}

TEST_CASE("pretty_json rounds numbers to 15 significant digits only when asked", "[json_pretty]") {
    // -11.8098 as a sum of turns leaves it one bit off: the exact text shows the noise, the rounded
    // text does not. 0.1 + 0.2 is the classic case.
    const double noisy = -11.809800000000001;
    CHECK(pretty_json(ordered_json(noisy)) == "-11.809800000000001");
    CHECK(pretty_json(ordered_json(noisy), NumberText::rounded) == "-11.8098");
    CHECK(pretty_json(ordered_json(0.1 + 0.2)) == "0.30000000000000004");
    CHECK(pretty_json(ordered_json(0.1 + 0.2), NumberText::rounded) == "0.3");
    // Inside containers the rounding applies to every float, and integers are left as they are.
    CHECK(pretty_json({{"p", {0.1 + 0.2, 7, -11.809800000000001}}}, NumberText::rounded) ==
          "{\n  \"p\": [0.3, 7, -11.8098]\n}");
    // Rounding keeps the value a user wrote: 15 digits carry every one of them.
    CHECK(pretty_json(ordered_json(0.123456789012345), NumberText::rounded) == "0.123456789012345");
    CHECK(pretty_json(ordered_json(1e300), NumberText::rounded) == "1e+300");
}
