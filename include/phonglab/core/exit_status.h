// What every phonglab program returns to the shell: the viewer, each command and the bench alike.
#pragma once

namespace phonglab {

inline constexpr int kExitOk = 0;
// Anything that is not the input's fault: no GL, a failed render, a resource that ran out (memory,
// the memory budget of docs/memory.md, disk space, a file size limit).
inline constexpr int kExitFailure = 1;
// A SceneError, an option out of range, an output path that cannot be written (no such directory,
// a directory in the way, no permission).
inline constexpr int kExitBadInput = 2;

}  // namespace phonglab
