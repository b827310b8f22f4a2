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

inline constexpr int kMaxVaryings = 8;
using Varyings = std::array<double, kMaxVaryings>;

struct RasterVertex {
    glm::dvec4 clip{0.0, 0.0, 0.0, 1.0};  // gl_Position
    Varyings varyings{};                  // interpolated perspective-correctly (GLSL's `smooth`)
};

// Whether a line covers a pixel (a sample) for every placement of its ends within kLineTieDistance
// of where the reference puts them (none), or only for some: drawn here but not by some (drawn),
// drawn by some but not here (undrawn). Triangles' fragments are none, except with triangle ties
// (RasterState), where the same holds for the placements of their vertices within
// kTriangleTieDistance.
enum class CoverageTie { none, drawn, undrawn };

// How far (window pixels, each axis) a line's ends may lie from the reference's double-precision
// ends in the GPU's float pipeline (vertex shader, perspective division, viewport, line setup):
// 8 float ulps of a window coordinate below 1024 px. How it was measured:
// docs/image-match.md#ties-where-gl-allows-either-outcome.
inline constexpr double kLineTieDistance = 1.0 / 2048.0;

// How far (window pixels, each axis) a triangle's vertices may lie from the reference's double-
// precision ones in the GPU's float vertex stage (the vertex shader's two float matrix products, the
// perspective division and the viewport): a vertex within it of a 1/256-pixel rounding boundary may
// snap either way. The measurement: docs/image-match.md#ties-where-gl-allows-either-outcome.
inline constexpr double kTriangleTieDistance = kLineTieDistance;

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
    bool front_facing = true;                      // gl_FrontFacing (lines: always true)
    // The conformant level: a drawn tie whose samples lie near shared edges only (RasterState's
    // shared_edges), where GL lets no sample go uncovered: the neighbour covers it, never nothing.
    bool across_shared_edge = false;
    CoverageTie coverage_tie = CoverageTie::none;  // of every sample in `coverage`
    // With RasterState::snapped_interpolation_bits: the depth and varyings at the centre from the
    // triangle's vertices snapped to that grid (the attribute planes of a GPU that sets them up from
    // its snapped window coordinates); otherwise equal to depth and varyings.
    double snapped_depth = 0.0;
    Varyings snapped_varyings{};

    // The depth at sample s of `layout`.
    double sample_depth(const SampleLayout& layout, int s) const;
};

enum class CullFace { none, back };  // front faces are counter-clockwise in window space (GL_CCW)

struct RasterState {
    int width = 0, height = 0;  // the viewport, covering the whole target
    CullFace cull = CullFace::back;
    HorizontalEdgeRule horizontal_edges = kLlvmpipeHorizontalEdgeRule;
    int varying_count = kMaxVaryings;  // only the first varying_count are clipped and interpolated
    bool line_ties = false;  // lines also report their coverage ties (CoverageTie), undrawn ones too
    SampleLayout samples{};  // more than one: multisampled, and lines are drawn as GL's rectangles
    // Triangles too report the samples whose coverage depends on which way a vertex within
    // kTriangleTieDistance of a rounding boundary snaps (multisampled, a sample near the outline).
    bool triangle_ties = false;
    // The conformant level (docs/image-match.md): with edge_latitude > 0, every sample within that
    // distance (window pixels) of a triangle's unsnapped edge is a coverage tie, whatever the sample
    // count: what a rasterizer of coarser subpixel precision, or with another tie rule, may decide
    // otherwise. With line_latitude > 0 a line's ties come from its ends moved by that much instead of
    // kLineTieDistance (one pixel: the latitude GL grants line rasterizers other than the diamond rule).
    double edge_latitude = 0.0;
    double line_latitude = 0.0;
    // Edge i (vertex i to i + 1) of the triangle given is shared with another drawn triangle, so that
    // a sample near it is covered by one of the two in any conformant rasterizer (GL 4.6 §14.6.1:
    // adjacent polygons produce a fragment on their shared edge exactly once). Clipped: none.
    std::array<bool, 3> shared_edges{};
    // The conformant level: with snapped_interpolation_bits > 0 each triangle fragment also carries
    // the depth and varyings interpolated from the vertices rounded to the nearest point of the
    // 2^-snapped_interpolation_bits grid (Fragment::snapped_depth, snapped_varyings); coverage is not
    // affected. GL leaves the precision of the attribute setup to the implementation.
    int snapped_interpolation_bits = 0;
    // A test's stand-in for such a GPU: the fragment's own depth and varyings are the snapped ones.
    bool interpolate_snapped = false;
};

// The distance (window pixels) a triangle's edge may lie from where the reference puts it in a
// rasterizer that snaps vertices to 2^-subpixel_bits pixel: half a step in x and in y moves a vertex,
// and so any point of an edge, by at most half a step times sqrt(2); the GPU's float vertex stage
// adds its kTriangleTieDistance in each axis.
double conformant_edge_latitude(int subpixel_bits);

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
// as llvmpipe reads them (setup_line.cpp says why). Single-sampled, as llvmpipe
// approximates GL's diamond-exit rule: one pixel per column of an x-major line (per row of a y-major
// one), a parallelogram one pixel across whose ends a diamond test moves; in general the first
// endpoint's pixel is drawn, the last one's not. Depth and varyings vary along the major axis only
// (llvmpipe's wide-line formula).
// With state.line_ties, the line is also set up with both ends moved by (±kLineTieDistance,
// ±kLineTieDistance): a pixel that one of these placements decides otherwise is a coverage tie,
// reported with CoverageTie::drawn or, not drawn here, CoverageTie::undrawn.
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
