// The tests' one way into Catch2, whichever major version CMake found (PHONGLAB_CATCH2_MAJOR):
// 3 where the distribution has it (Debian 13, Ubuntu 24.04), else 2.13 (Debian 12). The tests write
// Catch2 3's names; where 2.13 spells one differently, it is given the 3 name here.
#pragma once

#if PHONGLAB_CATCH2_MAJOR >= 3
#include <catch2/catch_all.hpp>

using Catch::Approx;  // 2.13 has it at global scope, and the tests write it so
#else
#define CATCH_CONFIG_EXTERNAL_INTERFACES  // the listener base class
#include <catch2/catch.hpp>

#include <string>

namespace Catch {
using EventListenerBase = TestEventListenerBase;
namespace Matchers {
// 2.13's Contains for strings; in 3, Contains is the range matcher.
inline StdString::ContainsMatcher ContainsSubstring(const std::string& text,
                                                    CaseSensitive::Choice sensitivity = CaseSensitive::Yes) {
    return Contains(text, sensitivity);
}
}  // namespace Matchers
}  // namespace Catch
#endif
