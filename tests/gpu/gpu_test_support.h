// Shared by the [gpu] tests: one headless renderer per process (PHONGLAB_CONTEXT=egl|osmesa picks
// it), and the image check that writes both images and the heat map under the build folder when it fails.
#pragma once

#include <string>

#include "phonglab/core/image_compare.h"
#include "phonglab/core/reference_renderer.h"
#include "phonglab/core/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::test {

HeadlessRenderer& headless();

// Empty on llvmpipe; on any other GL renderer, which of llvmpipe's rules the reference follows and
// that renderer may not (a failed image check adds it to its report).
std::string rasterizer_caveat(const std::string& gl_renderer);

struct MatchResult {
    Comparison comparison;
    std::string report;  // describe() plus, on failure, where the images were written
};

// Renders `scene` with the GPU and compares it with `reference` (alpha = coverage). On a mismatch
// writes <name>-gpu.png, <name>-reference.png and <name>-heatmap.png under the failures folder.
MatchResult check_against(const std::string& name, const Image& gpu, const Image& reference);

// The same against a CPU reference render, its depth ties decided as the GPU decided them
// (resolve_ties): either outcome of a tie is GL's.
MatchResult check_against(const std::string& name, const Image& gpu, const ReferenceRender& reference);

std::string failures_dir();

}  // namespace phonglab::test
