// The CPU reference: draws a scene the way GL does, through the same lighting functions as the
// shaders, so that a GPU image can be checked pixel by pixel (DESIGN.md "What the GPU image ... means").
#pragma once

#include <cstddef>
#include <vector>

#include "phonglab/core/image.h"
#include "phonglab/core/scene.h"

namespace phonglab {

struct ReferenceRender {
    Image image;               // RGBA, top row first; alpha 255 where covered, 0 where background
    Image alternative;         // the same, with each depth tie decided the other way (see resolve_ties)
    std::vector<float> depth;  // window-space depth in [0, 1] per pixel, top row first; 1 where background

    std::size_t depth_ties() const;  // pixels where the two images differ
};

// The reference as the GPU decided its depth ties: at each pixel where `alternative` differs from
// `reference`, whichever of the two is closer to `gpu`. A tie is a depth test between depths closer
// than float arithmetic can order (a normal line's first fragment on the surface it leaves): GL
// allows either outcome, so the match accepts either. Throws std::invalid_argument on different sizes.
Image resolve_ties(const Image& gpu, const Image& reference, const Image& alternative);

// GL's rules: pixel centres at (x + ½, y + ½), llvmpipe's fill rule (rasterizer.h), vertices snapped to
// the 1/256-pixel grid, perspective-correct interpolation, a depth test (GL_LESS), back faces culled,
// the shading rate of the scene; markers and normal lines as 1-pixel lines. An "auto" tessellation is
// resolved for width×height, as the GL renderer resolves it.
ReferenceRender render_reference(const Scene& scene, int width, int height);

// The same with the object's mesh given (a test flips one normal and shows the image check notices).
ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height);

}  // namespace phonglab
