// The reference's colour and depth buffer with its layers of other outcomes (the depth ties, and at
// the conformant level a third outcome and the snapped colours). Private to the reference renderer.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/sparse_layer.h"
#include "core/raster/rasterizer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "core/render/tie_layer.h"

namespace phonglab {

// GL's float → 8-bit UNORM conversion: round to nearest (llvmpipe's magic-number add rounds half to even).
inline std::uint8_t unorm8(double c) {
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

// Colour and depth, addressed in GL window coordinates (y up); the Image keeps its top row first.
// Each pixel holds `samples.count` samples, as a multisample framebuffer does: sample s of pixel x in
// column x · count + s (one sample: column x, the image itself). Beside the colour, the alternative:
// the samples with every depth tie decided the other way; at the conformant level also the second
// (a third outcome) and the snapped layer: each sample's colour as interpolated from the vertices
// snapped to the context's subpixel grid. The layers keep only where they differ from the image
// (tie_layer.h); resolved() resolves them all to pixels.
class Framebuffer {
public:
    Framebuffer(int width, int height, glm::dvec3 clear, const SampleLayout& samples)
        : samples_(samples),
          image_(width * samples.count, height),
          alternative_(image_),
          second_(image_),
          snapped_(image_),
          depth_(width * samples.count, height) {
        Rgba colour = rgba(clear, 0);
        for (std::size_t i = 0; i < image_.rgba.size(); i += 4) std::copy(colour.begin(), colour.end(), &image_.rgba[i]);
    }
    Framebuffer(const Framebuffer&) = delete;  // the layers point at image_
    Framebuffer& operator=(const Framebuffer&) = delete;

    struct DepthResult {
        bool passes = false;
        bool tie = false;                             // the GPU may decide the other way
        bool drawn() const { return passes || tie; }  // the fragment's colour is needed
    };
    struct SampleResults {
        std::array<DepthResult, kMaxSamples> at{};  // by sample; those outside the coverage: not drawn
        bool drawn() const {
            return std::any_of(at.begin(), at.end(), [](const DepthResult& r) { return r.drawn(); });
        }
    };

    // A fragment's two colours: from the reference's attribute planes, and from the snapped vertices'
    // (the conformant level's snapped layer; a line's are one colour).
    struct Colours {
        glm::dvec3 own, snapped;
    };

    // GL_LESS at each covered sample, the depth written where it passes; a tie also where the
    // depths differ by no more than `reach` more than kDepthTie (the snapped plane's depth change).
    SampleResults depth_test(const Fragment& fragment, double reach = 0.0);

    // A fragment that may be a coverage tie (rasterizer.h's CoverageTie: a line's, or a multisampled
    // triangle's): the tie has the other outcome, not drawn or drawn, in the alternative image, where
    // the depth test lets the fragment be seen.
    void draw_with_ties(const Fragment& fragment, Colours colour, double reach = 0.0);

    // The colour, alpha 255, at each sample where the test passed; at a tie the other outcome goes to
    // the alternative image: the old colour where it passed, the new one where it did not.
    // The snapped layer follows the image's decisions, each sample in its snapped colour.
    void draw(const Fragment& fragment, Colours colour, const SampleResults& results);

    // The image and its layers, a pixel each.
    SparseReferenceRender resolved() &&;

    // The window depth of each pixel, its samples' nearest, top row first.
    std::vector<float> resolved_depth() const;

    // The conformant level's lines: a line fragment may lie one pixel from where the reference
    // draws it (GL's latitude for line rasterizers), so its depth test is a tie wherever the depths
    // already drawn within one pixel of it span the incoming depth's distance to the stored one.
    void set_line_depth_latitude(bool on) { line_depth_latitude_ = on; }
    // And the line's own depth change over one pixel along it: a fragment a pixel off takes its
    // depth a pixel along the line.
    void set_line_depth_reach(double reach) { line_depth_reach_ = reach; }
    // The line records' test (one sample): a fragment here of this depth is in front of every depth
    // drawn within a pixel of it by more than the depth tie there and the line's reach.
    bool surely_in_front(int x, int y, double depth) const;
    void set_conformant(bool on) { conformant_ = on; }  // before anything is drawn

private:
    // Across a shared edge no conformant rasterizer leaves the sample uncovered: an uncovered
    // outcome kept there (the clear colour the sample held) goes.
    void forget_uncovered(int column, int row);

    std::uint32_t sample(int column, int row) const {
        return static_cast<std::uint32_t>(row) * static_cast<std::uint32_t>(image_.width) + static_cast<std::uint32_t>(column);
    }
    Rgba image_at(int column, int row) const {
        Rgba colour;
        std::copy_n(image_.pixel(column, row), 4, colour.begin());
        return colour;
    }
    // A new colour in the image where the layers keep what they showed: the old colour, or their own.
    void write_image(int column, int row, glm::dvec3 colour);

    // How close two depths at this sample must be for the GPU to order them either way.
    double depth_tie(int column, int y) const;

    // visit(s, column) for each sample s the fragment covers.
    template <class Visit>
    void for_each_sample(const Fragment& fragment, Visit&& visit) const {
        for (int s = 0; s < samples_.count; ++s)
            if (fragment.coverage & (1u << s)) visit(s, fragment.x * samples_.count + s);
    }

    // The resolve (glBlitFramebuffer of a multisample colour buffer): each channel the mean of the
    // pixel's samples, rounded to nearest, half to even, as llvmpipe's blit shader converts its float
    // average back to UNORM8. One sample: the image itself.
    static Image resolve(Image& samples, int count);

    // A tie's other outcome, unless it is the image's own sample: then an earlier tie's other
    // outcome there stays (the seam's coincident normal lines tie twice at one pixel).
    // At the conformant level a sample may have three outcomes (a line's tie over a surface's edge
    // tie, say): a second other outcome goes to the second layer, where the first holds another.
    void set_other_outcome(int column, int row, const Rgba& other);
    void set_other_outcome(int column, int row, glm::dvec3 colour);

    void set_snapped(int column, int row, glm::dvec3 colour) {
        if (conformant_) snapped_.set(sample(column, row), rgba(colour, 255));
    }

    static Rgba rgba(glm::dvec3 colour, std::uint8_t alpha) {
        return {unorm8(colour.r), unorm8(colour.g), unorm8(colour.b), alpha};
    }

    SampleLayout samples_;
    Image image_;  // the samples
    TieLayer alternative_, second_, snapped_;  // second_ and snapped_ at the conformant level only
    DepthBuffer depth_;
    bool line_depth_latitude_ = false;
    double line_depth_reach_ = 0.0;
    bool conformant_ = false;
};

}  // namespace phonglab
