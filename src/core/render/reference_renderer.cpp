// The CPU reference: the scene through frame_setup(), the rasterizer and shade(), drawn as the GL
// renderer draws it (object, normal lines, light markers) into an 8-bit UNORM colour buffer.
#include "phonglab/core/render/reference_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/lines.h"
#include "phonglab/core/model/mesh_edges.h"
#include "phonglab/core/raster/rasterizer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "core/render/line_recorder.h"
#include "core/render/tie_layer.h"

namespace phonglab {
namespace {

// GL's float → 8-bit UNORM conversion: round to nearest (llvmpipe's magic-number add rounds half to even).
std::uint8_t unorm8(double c) {
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

// Depths closer than this decide a GL_LESS test the reference cannot call for the GPU: both come
// from float arithmetic (the vertex stage, the window transform, the plane equations), good to a
// few 1e-7 near the far end of [0, 1]. Where a normal line leaves the surface, its first fragment
// and the surface are at one depth, and measured ties went either way.
constexpr double kDepthTie = 1e-6;

// Colour and depth, addressed in GL window coordinates (y up); the Image keeps its top row first.
// Each pixel holds `samples.count` samples, as a multisample framebuffer does: sample s of pixel x in
// column x · count + s (one sample: column x, the image itself). Beside the colour, the alternative:
// the samples with every depth tie decided the other way; at the conformant level also the second
// (a third outcome) and the snapped layer: each sample's colour as interpolated from the vertices
// snapped to the context's subpixel grid. The layers keep only where they differ from the image
// (tie_layer.h); finish() resolves them all to pixels.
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
    SampleResults depth_test(const Fragment& fragment, double reach = 0.0) {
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

    // A fragment that may be a coverage tie (rasterizer.h's CoverageTie: a line's, or a multisampled
    // triangle's): the tie has the other outcome, not drawn or drawn, in the alternative image, where
    // the depth test lets the fragment be seen.
    void draw_with_ties(const Fragment& fragment, Colours colour, double reach = 0.0) {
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

    // The colour, alpha 255, at each sample where the test passed; at a tie the other outcome goes to
    // the alternative image: the old colour where it passed, the new one where it did not.
    // The snapped layer follows the image's decisions, each sample in its snapped colour.
    void draw(const Fragment& fragment, Colours colour, const SampleResults& results) {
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

    // The image and its layers, a pixel each.
    SparseReferenceRender resolved() && {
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

    // The window depth of each pixel, its samples' nearest, top row first.
    std::vector<float> resolved_depth() const {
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

    // The conformant level's lines: a line fragment may lie one pixel from where the reference
    // draws it (GL's latitude for line rasterizers), so its depth test is a tie wherever the depths
    // already drawn within one pixel of it span the incoming depth's distance to the stored one.
    void set_line_depth_latitude(bool on) { line_depth_latitude_ = on; }
    // And the line's own depth change over one pixel along it: a fragment a pixel off takes its
    // depth a pixel along the line.
    void set_line_depth_reach(double reach) { line_depth_reach_ = reach; }
    // The line records' test (one sample): a fragment here of this depth is in front of every depth
    // drawn within a pixel of it by more than the depth tie there and the line's reach.
    bool surely_in_front(int x, int y, double depth) const {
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
    void set_conformant(bool on) { conformant_ = on; }  // before anything is drawn

private:
    // Across a shared edge no conformant rasterizer leaves the sample uncovered: an uncovered
    // outcome kept there (the clear colour the sample held) goes.
    void forget_uncovered(int column, int row) {
        for (TieLayer* layer : {&alternative_, &second_})
            if (layer->at(sample(column, row))[3] == 0) layer->forget(sample(column, row));
    }

    std::uint32_t sample(int column, int row) const {
        return static_cast<std::uint32_t>(row) * static_cast<std::uint32_t>(image_.width) + static_cast<std::uint32_t>(column);
    }
    Rgba image_at(int column, int row) const {
        Rgba colour;
        std::copy_n(image_.pixel(column, row), 4, colour.begin());
        return colour;
    }
    // A new colour in the image where the layers keep what they showed: the old colour, or their own.
    void write_image(int column, int row, glm::dvec3 colour) {
        std::uint32_t at = sample(column, row);
        alternative_.hold(at);
        if (conformant_) second_.hold(at), snapped_.hold(at);
        Rgba written = rgba(colour, 255);
        std::copy(written.begin(), written.end(), image_.pixel(column, row));
        alternative_.settle(at);
        if (conformant_) second_.settle(at), snapped_.settle(at);
    }

    // How close two depths at this sample must be for the GPU to order them either way.
    double depth_tie(int column, int y) const {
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

    // visit(s, column) for each sample s the fragment covers.
    template <class Visit>
    void for_each_sample(const Fragment& fragment, Visit&& visit) const {
        for (int s = 0; s < samples_.count; ++s)
            if (fragment.coverage & (1u << s)) visit(s, fragment.x * samples_.count + s);
    }

    // The resolve (glBlitFramebuffer of a multisample colour buffer): each channel the mean of the
    // pixel's samples, rounded to nearest, half to even, as llvmpipe's blit shader converts its float
    // average back to UNORM8. One sample: the image itself.
    static Image resolve(Image& samples, int count) {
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

    // A tie's other outcome, unless it is the image's own sample: then an earlier tie's other
    // outcome there stays (the seam's coincident normal lines tie twice at one pixel).
    // At the conformant level a sample may have three outcomes (a line's tie over a surface's edge
    // tie, say): a second other outcome goes to the second layer, where the first holds another.
    void set_other_outcome(int column, int row, const Rgba& other) {
        const std::uint32_t at = sample(column, row);
        const Rgba own = image_at(column, row), first = alternative_.at(at);
        if (other == own) return;
        if (conformant_ && first != own && other != first) second_.set(at, first);
        alternative_.set(at, other);
    }
    void set_other_outcome(int column, int row, glm::dvec3 colour) {
        set_other_outcome(column, row, rgba(colour, 255));
    }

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

// The vertex shader: eye-space position and normal (the view is a rotation and a translation, so
// its upper 3×3 is its own inverse transpose), then either both as varyings or Gouraud's colour.
std::vector<RasterVertex> shade_vertices(const Mesh& mesh, const Scene& scene, const FrameSetup& frame) {
    glm::dmat3 normal_matrix(frame.view);
    bool per_fragment = scene.lighting.shading == ShadingRate::fragment;
    std::vector<RasterVertex> out(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::dvec3 eye_position(frame.view * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));
        glm::dvec3 eye_normal = normal_matrix * glm::dvec3(mesh.vertices[i].normal);
        out[i].clip = frame.projection * glm::dvec4(eye_position, 1.0);
        glm::dvec3 first = eye_position, second = eye_normal;
        if (!per_fragment)
            first = shade(scene.material, frame.lights, scene.lighting.model, eye_position, eye_normal);
        for (int k = 0; k < 3; ++k) {
            out[i].varyings[k] = first[k];
            out[i].varyings[k + 3] = second[k];
        }
    }
    return out;
}

void draw_object(const Mesh& mesh, const Scene& scene, const FrameSetup& frame, Framebuffer& framebuffer,
                 int width, int height, const SampleLayout& samples, const std::optional<Conformance>& conformance,
                 int interpolation_grid_bits) {
    bool per_fragment = scene.lighting.shading == ShadingRate::fragment;
    std::vector<RasterVertex> vertices = shade_vertices(mesh, scene, frame);
    RasterState state{width, height, CullFace::back, kLlvmpipeHorizontalEdgeRule, per_fragment ? 6 : 3,
                      samples};
    // Multisampled, a sample near the outline is covered or not as the GPU's float vertex stage
    // snaps a vertex: those samples are ties (one sample, that is the coverage check's allowance).
    state.ties.triangle_ties = samples.count > 1;
    if (conformance) {
        state.ties.edge_latitude = conformant_edge_latitude(conformance->subpixel_bits);
        state.ties.snapped_interpolation_bits = conformance->subpixel_bits;
    }
    if (interpolation_grid_bits > 0) {
        state.ties.snapped_interpolation_bits = interpolation_grid_bits;
        state.ties.interpolate_snapped = true;
    }
    auto colour_at = [&](const Varyings& v) {
        return per_fragment ? shade(scene.material, frame.lights, scene.lighting.model, {v[0], v[1], v[2]},
                                    {v[3], v[4], v[5]})
                            : glm::dvec3(v[0], v[1], v[2]);
    };
    auto colours_of = [&](const Fragment& f) {
        glm::dvec3 own = colour_at(f.varyings);
        // Shaded again only where the snapped plane gives other varyings.
        bool same = state.ties.snapped_interpolation_bits == 0 || f.ties.snapped_varyings == f.varyings;
        return Framebuffer::Colours{own, same ? own : colour_at(f.ties.snapped_varyings)};
    };
    std::vector<std::array<bool, 3>> shared;
    if (conformance) {
        std::vector<glm::dvec4> clip(vertices.size());
        for (std::size_t i = 0; i < vertices.size(); ++i) clip[i] = vertices[i].clip;
        shared = shared_edges(mesh, clip, width, height);
    }
    auto fragment_shader = [&](const Fragment& f) {  // shaded once per pixel, at its centre
        double reach = std::abs(f.ties.snapped_depth - f.depth);
        if (f.ties.coverage_tie != CoverageTie::none) return framebuffer.draw_with_ties(f, colours_of(f), reach);
        Framebuffer::SampleResults depth = framebuffer.depth_test(f, reach);
        if (!depth.drawn()) return;
        framebuffer.draw(f, colours_of(f), depth);
    };
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        if (conformance) state.ties.shared_edges = shared[i / 3];
        rasterize_triangle(
            {vertices[mesh.indices[i]], vertices[mesh.indices[i + 1]], vertices[mesh.indices[i + 2]]}, state,
            fragment_shader);
    }
}

// A line's window depth change per pixel of its length (over its whole length where it is shorter
// than a pixel; 1, all of [0, 1], where an end is behind the eye and clipping decides).
double depth_per_pixel(const glm::dvec4& a, const glm::dvec4& b, int width, int height) {
    if (!(a.w > 0.0 && b.w > 0.0)) return 1.0;
    glm::dvec2 pa{a.x / a.w * width / 2.0, a.y / a.w * height / 2.0}, pb{b.x / b.w * width / 2.0, b.y / b.w * height / 2.0};
    double dz = std::abs(a.z / a.w - b.z / b.w) / 2.0, length = glm::length(pb - pa);
    return dz / std::max(length, 1.0) + (length < 1.0 ? dz : 0.0);
}

// GL_LINES, width 1, unlit, depth-tested against what is already drawn; each line recorded first
// where `recorder` is given (the conformant level at one sample).
void draw_lines(const std::vector<glm::vec3>& points, const glm::dmat4& model_view_projection,
                glm::dvec3 colour, Framebuffer& framebuffer, int width, int height,
                const SampleLayout& samples, bool conformant, LineRecorder* recorder) {
    RasterState state{width, height, CullFace::none, kLlvmpipeHorizontalEdgeRule, 0, samples};
    state.ties.line_ties = true;
    if (conformant) state.ties.line_latitude = kConformantLineLatitude;
    RasterState unmoved = state;  // the reference's own fragments, without the ties' placements
    unmoved.ties.line_ties = false;
    unmoved.ties.line_latitude = 0.0;
    const std::array<std::uint8_t, 4> rgba{unorm8(colour.r), unorm8(colour.g), unorm8(colour.b), 255};
    auto in_front = [&](int x, int y, double depth) { return framebuffer.surely_in_front(x, y, depth); };
    framebuffer.set_line_depth_latitude(conformant);
    auto fragment_shader = [&](const Fragment& f) { framebuffer.draw_with_ties(f, {colour, colour}); };
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
        RasterVertex a, b;
        a.clip = model_view_projection * glm::dvec4(glm::dvec3(points[i]), 1.0);
        b.clip = model_view_projection * glm::dvec4(glm::dvec3(points[i + 1]), 1.0);
        if (conformant) framebuffer.set_line_depth_reach(depth_per_pixel(a.clip, b.clip, width, height));
        if (recorder) {
            std::vector<IdealFragment> ideal;
            rasterize_line({a, b}, unmoved, [&](const Fragment& f) { ideal.push_back({f.x, f.y, f.depth}); });
            const glm::vec3 &p = points[i], &q = points[i + 1];
            recorder->add({p.x, p.y, p.z, q.x, q.y, q.z}, {a, b}, ideal, rgba, in_front);
        }
        rasterize_line({a, b}, state, fragment_shader);
    }
}

// Every render_reference: the scene drawn into `framebuffer`; interpolation_grid_bits > 0 only for
// the test's stand-in GPU. Returns the lines' record where they are judged as lines (the
// conformant level at one sample), to be finished once the framebuffer is.
std::optional<LineRecorder> draw_scene(const Scene& scene, const Mesh& mesh, int width, int height, const SampleLayout& samples,
                const std::optional<Conformance>& conformance, int interpolation_grid_bits, Framebuffer& framebuffer) {
    FrameSetup frame = frame_setup(scene, width, height);
    framebuffer.set_conformant(conformance.has_value());
    if (!camera_inside_object(scene))  // what the scene shows: camera_clearance.h
        draw_object(mesh, scene, frame, framebuffer, width, height, samples, conformance, interpolation_grid_bits);
    const bool conformant = conformance.has_value();
    std::optional<LineRecorder> recorder;  // lines judged as lines: the conformant level at one sample
    if (conformant && samples.count == 1) recorder.emplace(width, height);
    LineRecorder* lines = recorder ? &*recorder : nullptr;
    glm::dmat4 view_projection = frame.projection * frame.view;
    if (scene.overlays.normals)
        draw_lines(normal_lines(mesh, static_cast<float>(scene.overlays.normal_length)), view_projection,
                   kNormalLineColour, framebuffer, width, height, samples, conformant, lines);
    if (scene.overlays.light_markers) {
        std::vector<glm::vec3> marker = wire_sphere_lines(kMarkerRadius, kMarkerSlices, kMarkerStacks);
        for (std::size_t i = 0; i < frame.marker_centres.size(); ++i)
            draw_lines(marker, view_projection * glm::translate(glm::dmat4(1.0), frame.marker_centres[i]),
                       frame.marker_colours[i], framebuffer, width, height, samples, conformant, lines);
    }
    return recorder;
}

// The framebuffer's image and sparse layers, with the lines' record finished against them.
SparseReferenceRender resolved_render(Framebuffer&& framebuffer, std::optional<LineRecorder>&& lines) {
    SparseReferenceRender render = std::move(framebuffer).resolved();
    if (lines) render.lines = std::move(*lines).finish(render.image, render.alternatives);
    return render;
}

ReferenceRender render(const Scene& scene, const Mesh& mesh, int width, int height,
                       const std::vector<glm::dvec2>& sample_positions, const std::optional<Conformance>& conformance,
                       int interpolation_grid_bits) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_reference: the size must be positive");
    const SampleLayout samples = sample_layout(sample_positions);
    Framebuffer framebuffer(width, height, scene.background, samples);
    std::optional<LineRecorder> lines =
        draw_scene(scene, mesh, width, height, samples, conformance, interpolation_grid_bits, framebuffer);
    std::vector<float> depth = framebuffer.resolved_depth();
    SparseReferenceRender sparse = resolved_render(std::move(framebuffer), std::move(lines));
    ReferenceRender render{std::move(sparse.image), {}, std::move(depth), std::move(sparse.lines)};
    for (const SparseLayer& layer : sparse.alternatives) render.alternatives.push_back(dense_layer(layer, render.image));
    return render;
}

std::vector<glm::dvec2> scene_sample_positions(const Scene& scene) {
    std::optional<SamplePattern> pattern = reference_sample_pattern(scene.samples);
    if (!pattern)
        throw std::invalid_argument("render_reference: no sample positions for " +
                                    std::to_string(scene.samples) + " samples per pixel (sample_pattern.h)");
    return pattern->positions;
}

}  // namespace

ReferenceRender render_reference(const Scene& scene, int width, int height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_reference: the size must be positive");
    return render_reference(scene, build_object_mesh(resolved_object(scene, width, height)), width, height);
}

ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height) {
    return render_reference(scene, mesh, width, height, scene_sample_positions(scene));
}

ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                 const std::vector<glm::dvec2>& sample_positions) {
    return render_reference(scene, mesh, width, height, sample_positions, std::nullopt);
}

ReferenceRender render_reference(const Scene& scene, int width, int height, const Conformance& conformance) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_reference: the size must be positive");
    return render_reference(scene, build_object_mesh(resolved_object(scene, width, height)), width, height,
                            scene_sample_positions(scene), conformance);
}

ReferenceRender render_reference(const Scene& scene, const Mesh& mesh, int width, int height,
                                 const std::vector<glm::dvec2>& sample_positions,
                                 const std::optional<Conformance>& conformance) {
    return render(scene, mesh, width, height, sample_positions, conformance, 0);
}

SparseReferenceRender render_reference_sparse(const Scene& scene, int width, int height,
                                              const std::optional<Conformance>& conformance) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_reference: the size must be positive");
    const SampleLayout samples = sample_layout(scene_sample_positions(scene));
    Framebuffer framebuffer(width, height, scene.background, samples);
    std::optional<LineRecorder> lines = draw_scene(scene, build_object_mesh(resolved_object(scene, width, height)),
                                                   width, height, samples, conformance, 0, framebuffer);
    return resolved_render(std::move(framebuffer), std::move(lines));
}

ReferenceRender render_with_snapped_interpolation(const Scene& scene, int width, int height, int subpixel_bits) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_reference: the size must be positive");
    return render(scene, build_object_mesh(resolved_object(scene, width, height)), width, height,
                  scene_sample_positions(scene), std::nullopt, subpixel_bits);
}

std::size_t ReferenceRender::depth_ties() const { return count_ties(image, alternatives.front()); }

std::size_t ReferenceRender::free_pixels() const { return count_ties(image, alternatives); }

}  // namespace phonglab
