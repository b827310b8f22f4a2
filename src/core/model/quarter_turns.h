// cos and sin of (k quarter turns + an angle), from the angle's own cos and sin: the quarter turns
// cost no rounding, which is what keeps 90°, 180°, … (and v = ½, 1, …) exact.
#pragma once

#include <utility>

namespace phonglab {

// k may be any integer; returns {cos, sin}.
inline std::pair<double, double> add_quarter_turns(double c, double s, long long k) {
    switch (((k % 4) + 4) % 4) {
        case 0: return {c, s};
        case 1: return {-s, c};
        case 2: return {-c, -s};
        default: return {s, -c};
    }
}

}  // namespace phonglab
