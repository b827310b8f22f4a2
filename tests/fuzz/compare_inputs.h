// The property the compare fuzzer checks on any bytes, shared with the Catch test that replays its
// corpus: compare's readers (the image, the record of what drew it, the ties file and its line
// record) take the bytes as a file and either refuse it with a message a user can read, naming the
// file, or read it, and what they read holds together.
#pragma once

#include <string>
#include <string_view>

namespace phonglab::fuzz {

// What is wrong with how compare's readers handled `bytes` as a file, or an empty string when nothing is.
std::string compare_inputs_problem(std::string_view bytes);

}  // namespace phonglab::fuzz
