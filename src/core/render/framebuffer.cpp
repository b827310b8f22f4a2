// The reference's framebuffer (framebuffer.h): its depth test with ties, the other outcomes kept in
// its layers, and the multisample resolve.
#include "core/render/framebuffer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace phonglab {
namespace {

// Depths closer than this decide a GL_LESS test the reference cannot call for the GPU: both come
// from float arithmetic (the vertex stage, the window transform, the plane equations), good to a
// few 1e-7 near the far end of [0, 1]. Where a normal line leaves the surface, its first fragment
// and the surface are at one depth, and measured ties went either way.
constexpr double kDepthTie = 1e-6;

}  // namespace

Framebuffer::SampleResults Framebuffer::depth_test(const Fragment& fragment, double reach) {
    SampleResults results;
    for_each_sample(fragment, [&](int s, int column) {
        double depth = fragment.sample_depth(samples_, s);
        double stored = depth_.at(column, fragment.y);
        DepthResult& result = results.at[s];
        result.tie = std::abs(static_cast<float>(depth) - stored) <= depth_tie(column, fragment.y) + reach;
        result.passes = depth_.test_and_write(column, fragment.y, depth);
    });
    return results;
}

void Framebuffer::draw_with_ties(const Fragment& fragment, Colours colour, double reach) {
    if (fragment.ties.coverage_tie == CoverageTie::undrawn) {
        int row = image_.height - 1 - fragment.y;
        for_each_sample(fragment, [&](int s, int column) {
            float stored = depth_.at(column, fragment.y);
            auto incoming = static_cast<float>(fragment.sample_depth(samples_, s));
            if (!(incoming < stored || std::abs(double{incoming} - stored) <= depth_tie(column, fragment.y) + reach))
                return;
            set_other_outcome(column, row, colour.own);
            // Drawn by a GPU that snaps, over nothing: its snapped colour (over another primitive the
            // snapped layer keeps that one's, as the image does).
            if (conformant_ && snapped_.at(sample(column, row))[3] == 0) set_snapped(column, row, colour.snapped);
        });
        return;
    }
    SampleResults results = depth_test(fragment, reach);
    if (fragment.ties.coverage_tie == CoverageTie::drawn) {
        // Not drawn in the other outcome: there the alternative keeps what it holds, the old
        // sample or an earlier tie's other outcome (a neighbouring triangle's undrawn tie).
        int row = image_.height - 1 - fragment.y;
        for_each_sample(fragment, [&](int s, int column) {
            DepthResult& result = results.at[s];
            if (!result.passes || result.tie) return;  // a depth tie as well: draw() decides it
            Rgba old = image_at(column, row);
            write_image(column, row, colour.own);
            set_snapped(column, row, colour.snapped);
            // The conformant level keeps the sample undrawn by this primitive among its outcomes,
            // except across a shared edge, where the neighbour's undrawn tie gives the other one.
            if (conformant_ && !fragment.ties.across_shared_edge) set_other_outcome(column, row, old);
            if (conformant_ && fragment.ties.across_shared_edge) forget_uncovered(column, row);
            result.passes = false;  // drawn
        });
    }
    draw(fragment, colour, results);
}

void Framebuffer::draw(const Fragment& fragment, Colours colour, const SampleResults& results) {
    int row = image_.height - 1 - fragment.y;
    for_each_sample(fragment, [&](int s, int column) {
        const DepthResult& result = results.at[s];
        if (result.tie) {
            if (result.passes) {
                Rgba old = image_at(column, row);
                write_image(column, row, colour.own);
                set_snapped(column, row, colour.snapped);
                set_other_outcome(column, row, old);
            } else {
                set_other_outcome(column, row, colour.own);
            }
        } else if (result.passes) {  // every layer takes the image's colour, the snapped layer its own
            std::uint32_t at = sample(column, row);
            Rgba own = rgba(colour.own, 255);
            std::copy(own.begin(), own.end(), image_.pixel(column, row));
            alternative_.forget(at);
            if (conformant_) second_.forget(at);
            set_snapped(column, row, colour.snapped);
        }
    });
}

SparseReferenceRender Framebuffer::resolved() && {
    const int count = samples_.count;
    SparseReferenceRender render;
    if (count > 1) render.image = resolve(image_, count);
    const Image& pixels = count > 1 ? render.image : image_;
    render.alternatives.push_back(alternative_.resolved(count, pixels));
    if (conformant_) {
        render.alternatives.push_back(second_.resolved(count, pixels));
        render.alternatives.push_back(snapped_.resolved(count, pixels));
    }
    if (count == 1) render.image = std::move(image_);
    return render;
}

std::vector<float> Framebuffer::resolved_depth() const {
    const int count = samples_.count;
    const int width = image_.width / count, height = image_.height;
    std::vector<float> depth(static_cast<std::size_t>(width) * height);
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) {
            float nearest = depth_.at(x * count, height - 1 - row);
            for (int s = 1; s < count; ++s)
                nearest = std::min(nearest, depth_.at(x * count + s, height - 1 - row));
            depth[static_cast<std::size_t>(row) * width + x] = nearest;
        }
    return depth;
}

bool Framebuffer::surely_in_front(int x, int y, double depth) const {
    const float incoming = static_cast<float>(depth);
    const double margin = depth_tie(x, y) + line_depth_reach_;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int c = x + dx, r = y + dy;
            if (c >= 0 && r >= 0 && c < image_.width && r < image_.height && !(incoming + margin < depth_.at(c, r)))
                return false;
        }
    return true;
}

void Framebuffer::forget_uncovered(int column, int row) {
    for (TieLayer* layer : {&alternative_, &second_})
        if (layer->at(sample(column, row))[3] == 0) layer->forget(sample(column, row));
}

void Framebuffer::write_image(int column, int row, glm::dvec3 colour) {
    std::uint32_t at = sample(column, row);
    alternative_.hold(at);
    if (conformant_) second_.hold(at), snapped_.hold(at);
    Rgba written = rgba(colour, 255);
    std::copy(written.begin(), written.end(), image_.pixel(column, row));
    alternative_.settle(at);
    if (conformant_) second_.settle(at), snapped_.settle(at);
}

double Framebuffer::depth_tie(int column, int y) const {
    if (!line_depth_latitude_) return kDepthTie;
    const int count = samples_.count, rows = image_.height, columns = image_.width;
    float here = depth_.at(column, y), spread = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -count; dx <= count; dx += count) {
            int c = column + dx, r = y + dy;
            if (c >= 0 && r >= 0 && c < columns && r < rows) spread = std::max(spread, std::abs(depth_.at(c, r) - here));
        }
    return kDepthTie + spread + line_depth_reach_;
}

Image Framebuffer::resolve(Image& samples, int count) {
    if (count == 1) return std::move(samples);
    Image pixels(samples.width / count, samples.height);
    for (int row = 0; row < pixels.height; ++row)
        for (int x = 0; x < pixels.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int s = 0; s < count; ++s) sum += samples.pixel(x * count + s, row)[c];
                pixels.pixel(x, row)[c] =
                    static_cast<std::uint8_t>(std::nearbyint(static_cast<double>(sum) / count));
            }
    return pixels;
}

void Framebuffer::set_other_outcome(int column, int row, const Rgba& other) {
    const std::uint32_t at = sample(column, row);
    const Rgba own = image_at(column, row), first = alternative_.at(at);
    if (other == own) return;
    if (conformant_ && first != own && other != first) second_.set(at, first);
    alternative_.set(at, other);
}

void Framebuffer::set_other_outcome(int column, int row, glm::dvec3 colour) {
    set_other_outcome(column, row, rgba(colour, 255));
}

}  // namespace phonglab
