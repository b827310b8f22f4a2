// Shared by the [gpu] tests: one headless renderer per process (PHONGLAB_CONTEXT=egl|osmesa picks
// it), and the image check that writes both images and the heat map under the build folder when it fails.
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/core/sweep/verification_sweep.h"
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

// The level of the match for this context (exact on llvmpipe, else conformant: match_level.h), and
// what the sweep is told of the context (level, subpixel bits, whether 4 samples are offered).
MatchLevel context_level();
SweepContext sweep_context();

// The CPU reference as the context's level holds it: render_reference, and at the conformant level
// with the context's subpixel bits (at least GL's 4), whose ties the check then resolves.
ReferenceRender context_reference(const Scene& scene, int width, int height);
ReferenceRender context_reference(const Scene& scene, const Mesh& mesh, int width, int height);
ReferenceRender context_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                  const std::vector<glm::dvec2>& sample_positions);

// Why a test means nothing on this context, or empty: it holds llvmpipe's own choices (calibration),
// or needs `samples` per pixel the context does not offer at the reference's sample positions.
std::string needs_llvmpipe(const std::string& what);
std::string needs_samples(int samples);

// A test that does not apply says so on one line that ctest's SKIP_REGULAR_EXPRESSION reports as
// skipped (tests/CMakeLists.txt), with Catch2 3 and 2.13 alike, and asserts nothing.
#define PHONGLAB_SKIP_IF(reason_expression)                                               \
    if (std::string phonglab_skip_reason = (reason_expression); !phonglab_skip_reason.empty()) { \
        std::cout << "PHONGLAB-SKIPPED: " << phonglab_skip_reason << std::endl;             \
        return;                                                                           \
    }

}  // namespace phonglab::test
