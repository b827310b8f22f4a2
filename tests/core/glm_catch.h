// Lets Catch print glm vectors in failure messages instead of "{?}".
#pragma once

#include "catch_compat.h"

#include <cstdio>
#include <string>

#include <glm/vec3.hpp>

namespace Catch {

template <class T, glm::qualifier Q>
struct StringMaker<glm::vec<3, T, Q>> {
    static std::string convert(const glm::vec<3, T, Q>& v) {
        char text[96];
        std::snprintf(text, sizeof text, "(%.17g, %.17g, %.17g)", double(v.x), double(v.y), double(v.z));
        return text;
    }
};

}  // namespace Catch
