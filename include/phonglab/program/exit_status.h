// What every phonglab program returns to the shell: the viewer, each command and the bench alike.
#pragma once

namespace phonglab::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // anything that is not the input's fault: no GL, a failed render
inline constexpr int kExitBadInput = 2;  // a SceneError, an option out of range, an output path that cannot be written

}  // namespace phonglab::app
