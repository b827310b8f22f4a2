// The property the compare fuzzer checks on any bytes, shared with the Catch test that replays its
// corpus: compare's readers (the image, the record of what drew it, the ties file and its line
// record) take the bytes as a file and either refuse it with a message a user can read, naming the
// file, or read it, and what they read holds together.
#pragma once

#include <string>
#include <string_view>

namespace phonglab::fuzz {

// What is wrong with how compare's readers handled `bytes` as a file, or an empty string when nothing is.
// Where the PNG header claims more than kLargestFuzzedPixels, its pixels are decoded only with
// `decode_huge` (the corpus replay; the fuzzer leaves it out, since stb sets a buffer of the image's
// size aside first and one such input takes seconds where the others take a millisecond).
inline constexpr unsigned long long kLargestFuzzedPixels = 1ull << 22;
std::string compare_inputs_problem(std::string_view bytes, bool decode_huge = true);

}  // namespace phonglab::fuzz
