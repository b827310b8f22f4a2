// The bench's view of the accuracy sweep (verification_sweep.h): how often the auto N meets the error
// target over seeded random views, the worst case, and auto's frame time against the fastest fixed N
// that meets the target in each of those views.
#pragma once

#include <string>

#include "phonglab/headless/headless_renderer.h"

namespace phonglab::bench {

// Its section of the bench's tables: 8 views at up to 192² with `quick`, 24 at up to 384² without.
std::string report_sweep(HeadlessRenderer& gpu, bool quick);

}  // namespace phonglab::bench
