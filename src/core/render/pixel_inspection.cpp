// The inspector: the object's mesh rasterized as the reference rasterizes it, keeping the nearest
// fragment at one pixel with its eye-space position, normal and barycentric weights, then lit through
// shade_terms(), the code shade() adds up.
#include "phonglab/core/render/pixel_inspection.h"

#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/frame.h"
#include "core/model/surface_step.h"
#include "core/raster/rasterizer.h"

namespace phonglab {
namespace {

// Varyings: eye position (0–2), eye normal (3–5), and two barycentric weights (6, 7) of the
// triangle's own corners, interpolated as GL interpolates the colour of per-vertex shading.
struct Nearest {
    bool found = false;
    double depth = 2.0;
    std::size_t triangle = 0;
    Varyings varyings{};
};

RasterVertex raster_vertex(const Vertex& vertex, const FrameSetup& frame, int corner) {
    RasterVertex out;
    glm::dvec3 eye_position(frame.view * glm::dvec4(glm::dvec3(vertex.position), 1.0));
    glm::dvec3 eye_normal = glm::dmat3(frame.view) * glm::dvec3(vertex.normal);
    out.clip = frame.projection * glm::dvec4(eye_position, 1.0);
    for (int k = 0; k < 3; ++k) {
        out.varyings[k] = eye_position[k];
        out.varyings[k + 3] = eye_normal[k];
    }
    out.varyings[6] = corner == 0 ? 1.0 : 0.0;
    out.varyings[7] = corner == 1 ? 1.0 : 0.0;
    return out;
}

// The nearest front-facing fragment at GL window pixel (x, y), GL_LESS: the first of equal depths.
Nearest nearest_fragment(const Mesh& mesh, const FrameSetup& frame, int width, int height, int x, int y) {
    Nearest nearest;
    RasterState state{width, height, CullFace::back, kLlvmpipeHorizontalEdgeRule, kMaxVaryings, {}};
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        std::array<RasterVertex, 3> triangle;
        for (int c = 0; c < 3; ++c) triangle[c] = raster_vertex(mesh.vertices[mesh.indices[i + c]], frame, c);
        rasterize_triangle(triangle, state, [&](const Fragment& f) {
            if (f.x != x || f.y != y || !(static_cast<float>(f.depth) < static_cast<float>(nearest.depth)))
                return;
            nearest = {true, f.depth, i, f.varyings};
        });
    }
    return nearest;
}

glm::dvec3 exact_normal_at(const ObjectSettings& object, glm::dvec3 p) {
    return safe_normalize(object.shape == Shape::egg ? egg_implicit_gradient(p) : p);
}

// Per-vertex shading: each corner lit, and the lights' contributions blended by the weights.
void shade_per_vertex(PixelInspection& out, const Scene& scene, const FrameSetup& frame, const Mesh& mesh,
                      const Nearest& nearest) {
    out.per_vertex = true;
    double w0 = nearest.varyings[6], w1 = nearest.varyings[7];
    const double weights[3] = {w0, w1, 1.0 - w0 - w1};
    out.terms = ShadeTerms{};
    out.terms.lights.resize(frame.lights.size());
    for (int c = 0; c < 3; ++c) {
        const Vertex& vertex = mesh.vertices[mesh.indices[nearest.triangle + c]];
        InspectedVertex& corner = out.vertices[c];
        corner.world_position = glm::dvec3(vertex.position);
        glm::dvec3 eye_position(frame.view * glm::dvec4(corner.world_position, 1.0));
        corner.terms = shade_terms(scene.material, frame.lights, scene.lighting.model, eye_position,
                                   glm::dmat3(frame.view) * glm::dvec3(vertex.normal));
        corner.weight = weights[c];
        out.terms.base = corner.terms.base;
        out.terms.colour += corner.weight * corner.terms.colour;
        for (std::size_t l = 0; l < frame.lights.size(); ++l)
            out.terms.lights[l].contribution += corner.weight * corner.terms.lights[l].contribution;
    }
}

}  // namespace

std::optional<PixelInspection> inspect_pixel(const Scene& scene, int width, int height, int x, int row) {
    if (x < 0 || row < 0 || x >= width || row >= height)
        throw std::invalid_argument("inspect_pixel: the pixel is outside the image");
    FrameSetup frame = frame_setup(scene, width, height);
    Mesh mesh = build_object_mesh(resolved_object(scene, width, height));
    Nearest nearest = nearest_fragment(mesh, frame, width, height, x, height - 1 - row);
    if (!nearest.found) return std::nullopt;
    PixelInspection out;
    out.x = x;
    out.row = row;
    const Varyings& v = nearest.varyings;
    out.eye_position = {v[0], v[1], v[2]};
    glm::dvec3 eye_normal{v[3], v[4], v[5]};
    glm::dmat4 world_of_eye = glm::inverse(frame.view);
    out.world_position = glm::dvec3(world_of_eye * glm::dvec4(out.eye_position, 1.0));
    out.drawn_normal = safe_normalize(glm::dmat3(world_of_eye) * eye_normal);
    out.light_world_positions = frame.marker_centres;
    if (scene.lighting.shading == ShadingRate::vertex) {
        shade_per_vertex(out, scene, frame, mesh, nearest);
    } else if (scene.lighting.shading == ShadingRate::surface) {
        SurfacePoint point = step_onto_surface(scene.object, frame.view, out.eye_position, out.world_position);
        out.surface = InspectedSurfacePoint{glm::dvec3(world_of_eye * glm::dvec4(point.position, 1.0)),
                                            glm::dmat3(world_of_eye) * point.normal, point.steps,
                                            point.on_surface};
        out.terms = shade_terms(scene.material, frame.lights, scene.lighting.model, point.position, point.normal);
    } else {
        out.terms = shade_terms(scene.material, frame.lights, scene.lighting.model, out.eye_position, eye_normal);
    }
    out.exact = intersect_object(pixel_ray(frame, width, height, x, row), scene.object);
    if (out.exact) {
        out.exact_normal = exact_normal_at(scene.object, out.exact->position);
        glm::dvec3 eye_hit(frame.view * glm::dvec4(out.exact->position, 1.0));
        out.exact_colour = shade(scene.material, frame.lights, scene.lighting.model, eye_hit,
                                 glm::dmat3(frame.view) * out.exact->normal);
    }
    return out;
}

}  // namespace phonglab
