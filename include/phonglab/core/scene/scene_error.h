// The one error type of bad input, at the bottom of the scene wing: the JSON reader, the checks and
// the scene file all throw it, and every program exits 2 on it (phonglab/core/exit_status.h).
#pragma once

#include <stdexcept>

namespace phonglab {

// Bad input, with a message a user can act on, e.g.
// "scene.json: /lights/1/diffuse/2: 1.5 is outside [0, 1]".
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace phonglab
