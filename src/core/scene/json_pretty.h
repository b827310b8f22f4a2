// JSON text as phonglab writes its scene files: indented by two, an array of numbers on one line.
// Private to phonglab_core.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phonglab {

// How a number that is not whole is written.
enum class NumberText {
    exact,     // the shortest text that reads back as the same double (nlohmann's own)
    rounded,   // the shortest text of the double rounded to 15 significant digits: -11.8098, not
               // -11.809800000000001 (what a sum of turns left of -11.8098 in its last bit)
};

std::string pretty_json(const nlohmann::ordered_json& value, NumberText numbers = NumberText::exact);

}  // namespace phonglab
