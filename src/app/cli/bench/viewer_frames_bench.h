// The bench's table of viewer-like frames: what the student's actions cost a frame at 800x800 (a
// still frame, a colour step, a camera drag, a light drag, each with the help off and on), through
// the viewer's own frame (viewer_frame.h) in a headless context, beside the way the earlier viewer
// drew drags (N estimated every frame of a drag).
#pragma once

#include <string>

#include "phonglab/core/scene/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::bench {

// The table (medians over `frames` frames each, in interleaved turns; the ratio to a still frame).
std::string report_viewer_frames(HeadlessRenderer& gpu, const Scene& scene, int frames);

}  // namespace phonglab::bench
