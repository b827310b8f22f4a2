// printf into a std::string: the bench's tables are printed and kept for bench.txt alike.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

namespace phonglab::bench {

[[gnu::format(printf, 1, 0)]] inline std::string vprintf_text(const char* format, std::va_list arguments) {
    std::va_list again;
    va_copy(again, arguments);
    std::vector<char> text(static_cast<std::size_t>(std::vsnprintf(nullptr, 0, format, arguments)) + 1);
    std::vsnprintf(text.data(), text.size(), format, again);
    va_end(again);
    return text.data();
}

[[gnu::format(printf, 1, 2)]] inline std::string printf_text(const char* format, ...) {
    std::va_list arguments;
    va_start(arguments, format);
    std::string text = vprintf_text(format, arguments);
    va_end(arguments);
    return text;
}

}  // namespace phonglab::bench
