// JSON text as phonglab writes its scene files: indented by two, an array of numbers on one line.
// Private to phonglab_core.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phonglab {

// How a number that is not whole is written.
enum class NumberText {
    exact,    // the shortest text that reads back as the same double (nlohmann's own)
    rounded,  // the shortest text of the double rounded to 15 significant digits: -11.8098, not
              // -11.809800000000001 (what a sum of turns left of -11.8098 in its last bit)
};

// `kept`: the document `value` was edited from. A number that it holds at the same place with the
// same value is written as nlohmann writes what it read, whatever `numbers` says: a file's 20.0
// stays 20.0 and its 0.5 stays 0.5 (its spellings that no double keeps, 1e-3 or 0.50, become 0.001
// and 0.5).
std::string pretty_json(const nlohmann::ordered_json& value, NumberText numbers = NumberText::exact,
                        const nlohmann::ordered_json* kept = nullptr);

}  // namespace phonglab
