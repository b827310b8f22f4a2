// The GL-rules rasterizer behind the CPU reference: clip-space triangles and lines in, fragments out
// through a callback, like tinyrenderer's rasterize(triangle, shader, image), following llvmpipe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/raster/raster_ties.h"
#include "core/raster/varyings.h"

namespace phonglab {

// llvmpipe snaps window coordinates to 1/256 pixel (FIXED_ORDER 8 in lp_setup_tri.c).
inline constexpr int kSubpixelBits = 8;

// Which horizontal edge owns the pixel centres that lie exactly on it, in GL window coordinates
// (y up). Left edges always own theirs; on llvmpipe the bottom one does, on window-system buffers and
// FBOs alike (docs/image-match.md#the-reference-follows-llvmpipe).
enum class HorizontalEdgeRule { bottom, top };
inline constexpr HorizontalEdgeRule kLlvmpipeHorizontalEdgeRule = HorizontalEdgeRule::bottom;

// Primitives are clipped against the whole view volume, |x|, |y|, |z| ≤ w, where llvmpipe's draw
// module clips them: no guard band, since the new vertices snap to the grid too.

struct RasterVertex {
    glm::dvec4 clip{0.0, 0.0, 0.0, 1.0};  // gl_Position
    Varyings varyings{};                  // interpolated perspective-correctly (GLSL's `smooth`)
};

// Where coverage and depth are decided within a pixel, in 1/256 pixel (kSubpixelBits) from its
// lower left corner: one sample at the centre by default (GL without multisampling), or a
// multisample framebuffer's sample positions (sample_pattern.h), each on llvmpipe's grid.
inline constexpr int kMaxSamples = 16;
struct SampleLayout {
    struct Offset {
        std::int64_t x = 0, y = 0;
    };
    int count = 1;
    std::array<Offset, kMaxSamples> at{{{1 << (kSubpixelBits - 1), 1 << (kSubpixelBits - 1)}}};
};

// The layout of positions in [0, 1]² (y up), snapped to the grid; throws std::invalid_argument for
// none, more than kMaxSamples, or one outside the pixel.
SampleLayout sample_layout(const std::vector<glm::dvec2>& positions);

struct Fragment {
    int x = 0, y = 0;    // GL window coordinates: centre at (x + ½, y + ½), y up from the bottom row
    double depth = 0.0;  // gl_FragCoord.z: window-space depth, (z_ndc + 1) / 2, at the pixel centre
    glm::dvec2 depth_slope{0.0};  // ∂depth/∂x, ∂depth/∂y per pixel: a sample's depth is the plane's there
    unsigned coverage = 1;        // bit s: sample s of the layout is covered (one sample: always 1)
    Varyings
        varyings{};  // at the pixel centre, covered or not (GLSL's default, not centroid); see rasterize_line
    bool front_facing = true;  // gl_FrontFacing (lines: always true)
    FragmentTies ties{};       // what RasterState::ties asked for (raster_ties.h)

    // The depth at sample s of `layout`.
    double sample_depth(const SampleLayout& layout, int s) const;
};

enum class CullFace { none, back };  // front faces are counter-clockwise in window space (GL_CCW)

struct RasterState {
    int width = 0, height = 0;  // the viewport, covering the whole target
    CullFace cull = CullFace::back;
    HorizontalEdgeRule horizontal_edges = kLlvmpipeHorizontalEdgeRule;
    int varying_count = kMaxVaryings;  // only the first varying_count are clipped and interpolated
    SampleLayout samples{};  // more than one: multisampled, and lines are drawn as GL's rectangles
    TieState ties{};         // the ties reported and the conformant level's latitudes (raster_ties.h)
};

// Called for each pixel with a covered sample, in no promised order: once per primitive, but a
// multisampled line's pixel once per half of its rectangle that covers a sample of it, and with
// line or triangle ties once per CoverageTie of its samples.
using FragmentShader = std::function<void(const Fragment&)>;

// One triangle (GL_TRIANGLES): clipped (a fan of triangles, each set up on its own), snapped to the
// 1/256 grid, culled, filled by the rule above with pixel centres at (x + ½, y + ½). Coverage uses
// the snapped vertices, interpolation the unsnapped ones, as llvmpipe does.
void rasterize_triangle(const std::array<RasterVertex, 3>& triangle, const RasterState& state,
                        const FragmentShader& shader);

// One 1-pixel-wide segment (GL_LINES, width 1). Multisampled, it is GL's rectangle, as llvmpipe
// draws lines whenever multisampling is on (Mesa's state tracker sets line_rectangular): one pixel
// wide, centred on the segment, from end to end, its corners snapped as lp_setup_line.c snaps them,
// dropped or cut where llvmpipe's bounding box and tiles drop or cut it; depth and varyings then
// follow GL's projection onto the segment, read half a pixel up and to the right of the pixel centre
// as llvmpipe reads them (setup_line.cpp says why). Single-sampled, as llvmpipe approximates GL's
// diamond-exit rule: one pixel per column of an x-major line (per row of a y-major one), a
// parallelogram one pixel across whose ends a diamond test moves; in general the first endpoint's
// pixel is drawn, the last one's not. Depth and varyings vary along the major axis only (llvmpipe's
// wide-line formula). Its coverage ties, with state.ties.line_ties: TieState::line_ties.
void rasterize_line(const std::array<RasterVertex, 2>& line, const RasterState& state,
                    const FragmentShader& shader);

// A depth buffer with GL_LESS, cleared to 1; (x, y) in GL window coordinates. It keeps floats: a
// finite precision like the GPU's 24-bit buffer, at a third of the memory of doubles.
class DepthBuffer {
public:
    DepthBuffer(int width, int height)
        : width_(width), depth_(static_cast<std::size_t>(width) * height, 1.0f) {}

    // True, and the depth written, when depth is less than the stored value.
    bool test_and_write(int x, int y, double depth) {
        float& stored = depth_[static_cast<std::size_t>(y) * width_ + x];
        auto incoming = static_cast<float>(depth);
        if (!(incoming < stored)) return false;
        stored = incoming;
        return true;
    }
    float at(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }

private:
    int width_;
    std::vector<float> depth_;  // bottom row first, as GL counts rows
};

}  // namespace phonglab
