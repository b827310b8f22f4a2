// What `phonglab render` holds at its peak, by backend, and the budget it keeps to: a render that
// would need more is refused before any work (docs/memory.md has the model and its measurements).
#pragma once

#include <cstdint>
#include <string>

#include "app/cli/render/render_options.h"

namespace phonglab::cli {

// 4 GiB: half of a student's 8 GB laptop, whatever the machine it runs on has, so that a size that
// renders on one machine renders on every other (docs/memory.md says why a fixed figure).
inline constexpr std::uint64_t kRenderMemoryBudget = std::uint64_t{4} << 30;

// The peak resident memory of `render --backend BACKEND --size WxH` at `samples` per pixel, in bytes.
std::uint64_t render_peak_bytes(Backend backend, int width, int height, int samples);

// Empty where that fits kRenderMemoryBudget; else the refusal, with both figures:
// "--size 16384x16384 --samples 4: the reference backend would need 10.8 GB; at most 4.3 GB ...".
std::string render_memory_refusal(Backend backend, int width, int height, int samples);

}  // namespace phonglab::cli
