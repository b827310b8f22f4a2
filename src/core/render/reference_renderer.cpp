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
#include "core/model/mesh_edges.h"
#include "core/model/surface_step.h"
#include "core/raster/rasterizer.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "core/render/framebuffer.h"
#include "core/render/line_recorder.h"

namespace phonglab {
namespace {

// The vertex shader: eye-space position and normal (the view is a rotation and a translation, so
// its upper 3×3 is its own inverse transpose), then either both as varyings or Gouraud's colour; the
// surface rate hands on the object-space position in the normal's place, as object.vert does.
std::vector<RasterVertex> shade_vertices(const Mesh& mesh, const Scene& scene, const FrameSetup& frame) {
    glm::dmat3 normal_matrix(frame.view);
    bool per_fragment = scene.lighting.shading != ShadingRate::vertex;
    std::vector<RasterVertex> out(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::dvec3 eye_position(frame.view * glm::dvec4(glm::dvec3(mesh.vertices[i].position), 1.0));
        glm::dvec3 eye_normal = normal_matrix * glm::dvec3(mesh.vertices[i].normal);
        out[i].clip = frame.projection * glm::dvec4(eye_position, 1.0);
        glm::dvec3 first = eye_position, second = eye_normal;
        if (scene.lighting.shading == ShadingRate::surface) second = glm::dvec3(mesh.vertices[i].position);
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
    bool per_fragment = scene.lighting.shading != ShadingRate::vertex;
    bool on_surface = scene.lighting.shading == ShadingRate::surface;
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
        if (!per_fragment) return glm::dvec3(v[0], v[1], v[2]);
        if (on_surface) {
            SurfacePoint point = step_onto_surface(scene.object, frame.view, {v[0], v[1], v[2]}, {v[3], v[4], v[5]});
            return shade(scene.material, frame.lights, scene.lighting.model, point.position, point.normal);
        }
        return shade(scene.material, frame.lights, scene.lighting.model, {v[0], v[1], v[2]}, {v[3], v[4], v[5]});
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
