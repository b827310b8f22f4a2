// The proof in the page: the frame the browser's WebGL drew, matched against the CPU reference of the
// same scene (docs/image-match.md) at the conformant level, as for any GL but llvmpipe, with the heat
// map of their differences.
#pragma once

#include <string>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::web {

// A deliberately wrong GPU image, so that a test can show the match fails where it should: every
// covered pixel's red raised by kPerturbedRed / 255, as a wrong lighting equation might.
enum class Perturbation { none, brighter_red };
inline constexpr int kPerturbedRed = 8;

struct ReferenceCheck {
    bool matches = false;
    std::string report;    // the level and why, then describe()'s lines, one check a line
    std::string heat_png;  // the heat map (heatmap.h) as PNG bytes
    std::string heat_legend;
    double gpu_ms = 0.0, reference_ms = 0.0, match_ms = 0.0;
};

// Draws `scene` with plain markers into an offscreen width×height target of its own (so that coverage
// survives in alpha; the canvas has none to give), reads it back and matches it. Leaves the canvas's
// framebuffer bound.
ReferenceCheck check_against_reference(gl::Renderer& renderer, const Scene& scene, int width, int height,
                                       Perturbation perturbation);

}  // namespace phonglab::web
