// The inspected pixel told as text, term by term with the equation's names, or as JSON with the same
// numbers: `colour` (the reference's clamped RGB), `gpu`, `base`, and `lights` with each one's
// `contribution`, so that base plus the contributions, clamped, is colour.
#include "phonglab/core/render/inspection_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <nlohmann/json.hpp>

#include "phonglab/core/scene/term_view.h"

namespace phonglab {
namespace {


// The largest channel difference of two colours 0..1, in 1/255, as a signed-free figure.
std::string diff255(glm::dvec3 a, glm::dvec3 b) {
    glm::dvec3 d = glm::abs(a - b) * 255.0;
    char text[32];
    std::snprintf(text, sizeof text, "%.2f/255", std::max({d.r, d.g, d.b}));
    return text;
}

double angle_degrees(glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

bool fixed_function(const Scene& scene) { return scene.lighting.model.model == LightingModel::fixed_function; }

void light_text(std::ostream& out, const Scene& scene, const LightTerms& t, glm::dvec3 world, int index) {
    const bool ff = fixed_function(scene);
    char head[256];
    std::snprintf(head, sizeof head, "light %d at %s (world): d = %.4f, attenuation 1/(a + b*d + c*d^2) = %.4f, "
                  "N.L = %.4f, %s = %.4f\n", index, vector_text(world).c_str(), t.distance, t.attenuation, t.n_dot_l,
                  ff ? "N.H" : "R.V", t.specular_dot);
    out << head;
    out << "  ambient   ka*Ia                 " << vector_text(t.ambient) << "\n";
    out << "  diffuse   kd*Id*max(N.L, 0)     " << vector_text(t.diffuse) << "\n";
    out << "  specular  ks*Is*max(" << (ff ? "N.H" : "R.V") << ", 0)^n   " << vector_text(t.specular) << "\n";
    out << "  adds      " << (ff ? "att*(ambient + diffuse + specular)" : "ambient + (diffuse + specular)*att")
        << " = " << vector_text(t.contribution) << "\n";
}

void vertices_text(std::ostream& out, const PixelInspection& in) {
    out << "per-vertex (Gouraud) shading: the triangle's vertex colours, blended by the weights at the pixel centre\n";
    for (int c = 0; c < 3; ++c) {
        const InspectedVertex& v = in.vertices[c];
        char line[200];
        std::snprintf(line, sizeof line, "  vertex %d at %s: weight %.4f, colour %s\n", c,
                      vector_text(v.world_position).c_str(), v.weight, vector_text(v.terms.colour).c_str());
        out << line;
    }
}

}  // namespace

std::string vector_text(glm::dvec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4f, %.4f, %.4f)", v.x, v.y, v.z);
    return text;
}

std::string colour_in_bytes(glm::dvec3 c) {
    char text[64];
    glm::dvec3 b = glm::round(glm::clamp(c, 0.0, 1.0) * 255.0);
    std::snprintf(text, sizeof text, "(%d, %d, %d)/255", int(b.r), int(b.g), int(b.b));
    return text;
}

std::string inspection_text(const Scene& scene, const PixelInspection& in, const DrawnColours& drawn) {
    std::ostringstream out;
    out << "pixel " << in.x << "," << in.row << " (row 0 at the top), the object alone (no overlays), one sample at its centre\n";
    out << "model: " << (fixed_function(scene) ? "fixed-function" : "phong") << ", shading: "
        << (in.per_vertex ? "per vertex (Gouraud)" : in.surface ? "on the surface" : "per fragment (Phong)") << "\n";
    out << "surface point (world): " << vector_text(in.world_position) << "\n";
    if (in.surface)
        out << "moved onto the surface along the view ray in " << in.surface->steps << " Newton steps: "
            << vector_text(in.surface->world_position) << ", normal " << vector_text(in.surface->world_normal)
            << (in.surface->on_surface ? "" : " (the ray misses the surface: the last step's point)") << "\n";
    if (in.exact && scene.object.shape == Shape::egg)
        out << "egg parameters at the exact hit: u = " << in.exact->u << ", v = " << in.exact->v << "\n";
    out << "normal as drawn (" << (scene.object.shape == Shape::sphere ? "sphere" : scene.object.normals == NormalMode::fixed ? "fixed" : "raw")
        << ", interpolated): " << vector_text(in.drawn_normal) << "\n";
    if (in.exact)
        out << "exact normal: " << vector_text(in.exact_normal) << ", " << angle_degrees(in.drawn_normal, in.exact_normal)
            << " degrees from the drawn one\n";
    if (in.per_vertex) {
        vertices_text(out, in);
        for (int c = 0; c < 3; ++c) {
            out << "vertex " << c << ":\n";
            for (std::size_t l = 0; l < in.vertices[c].terms.lights.size(); ++l)
                light_text(out, scene, in.vertices[c].terms.lights[l], in.light_world_positions[l], int(l));
        }
        for (std::size_t l = 0; l < in.terms.lights.size(); ++l)
            out << "light " << l << " adds at the pixel (weighted): " << vector_text(in.terms.lights[l].contribution) << "\n";
    } else {
        for (std::size_t l = 0; l < in.terms.lights.size(); ++l)
            light_text(out, scene, in.terms.lights[l], in.light_world_positions[l], int(l));
    }
    glm::dvec3 sum = in.terms.base;
    for (const LightTerms& t : in.terms.lights) sum += t.contribution;
    out << "base (" << (fixed_function(scene) ? "ka*Ga" : "none in phong") << "): " << vector_text(in.terms.base) << "\n";
    out << "sum: " << vector_text(sum) << ", clamped: " << vector_text(glm::clamp(sum, 0.0, 1.0)) << "\n";
    if (in.per_vertex && glm::any(glm::greaterThan(glm::abs(glm::clamp(sum, 0.0, 1.0) - in.terms.colour), glm::dvec3(1e-9))))
        out << "a vertex colour was clamped before the blend: the colour is the weighted vertex colours, not the "
               "clamped sum of the weighted contributions\n";
    out << "colour (reference): " << vector_text(in.terms.colour) << " = " << colour_in_bytes(in.terms.colour) << "\n";
    if (scene.lighting.model.term != LightingTerm::colour)
        out << "drawn as a term view (" << term_description(scene)
            << "): the reference and the GPU below drew that view, the terms above make the colour\n";
    out << "reference drew:     " << colour_in_bytes(drawn.reference) << ", " << diff255(drawn.reference, in.terms.colour) << " from the colour\n";
    if (drawn.gpu)
        out << "GPU drew:           " << colour_in_bytes(*drawn.gpu) << ", " << diff255(*drawn.gpu, drawn.reference)
            << " from the reference (" << drawn.gpu_note << ")\n";
    else
        out << "GPU:                " << drawn.gpu_note << "\n";
    if (in.exact)
        out << "exact surface:      " << vector_text(in.exact_colour) << " = " << colour_in_bytes(in.exact_colour) << ", "
            << diff255(in.exact_colour, in.terms.colour) << " from the colour\n";
    else
        out << "exact surface:      the pixel-centre ray misses it (the mesh's outline lies outside the surface's)\n";
    return out.str();
}

namespace {

nlohmann::json rgb(glm::dvec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json light_json(const LightTerms& t, glm::dvec3 world) {
    return {{"position", rgb(world)}, {"eye_position", rgb(t.light_position)}, {"d", t.distance},
            {"attenuation", t.attenuation}, {"n_dot_l", t.n_dot_l}, {"specular_dot", t.specular_dot},
            {"ambient", rgb(t.ambient)}, {"diffuse", rgb(t.diffuse)}, {"specular", rgb(t.specular)},
            {"contribution", rgb(t.contribution)}};
}

nlohmann::json lights_json(const std::vector<LightTerms>& lights, const std::vector<glm::dvec3>& world) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t l = 0; l < lights.size(); ++l) out.push_back(light_json(lights[l], world[l]));
    return out;
}

}  // namespace

std::string inspection_json(const Scene& scene, const PixelInspection& in, const DrawnColours& drawn) {
    nlohmann::json out;
    out["pixel"] = {in.x, in.row};
    out["model"] = fixed_function(scene) ? "fixed-function" : "phong";
    out["shading"] = shading_rate_name(scene.lighting.shading);
    out["position"] = rgb(in.world_position);
    out["normal"] = rgb(in.drawn_normal);
    out["base"] = rgb(in.terms.base);
    out["lights"] = lights_json(in.terms.lights, in.light_world_positions);
    out["colour"] = rgb(in.terms.colour);
    out["reference"] = rgb(drawn.reference);
    out["gpu"] = drawn.gpu ? rgb(*drawn.gpu) : nlohmann::json(nullptr);
    out["gpu_note"] = drawn.gpu_note;
    if (in.exact) {
        out["exact"] = {{"colour", rgb(in.exact_colour)}, {"normal", rgb(in.exact_normal)},
                        {"position", rgb(in.exact->position)}, {"u", in.exact->u}, {"v", in.exact->v}};
    } else {
        out["exact"] = nullptr;
    }
    if (in.surface)
        out["surface"] = {{"position", rgb(in.surface->world_position)}, {"normal", rgb(in.surface->world_normal)},
                          {"steps", in.surface->steps}, {"on_surface", in.surface->on_surface}};
    if (in.per_vertex) {
        nlohmann::json vertices = nlohmann::json::array();
        for (const InspectedVertex& v : in.vertices)
            vertices.push_back({{"position", rgb(v.world_position)}, {"weight", v.weight},
                                {"colour", rgb(v.terms.colour)}, {"base", rgb(v.terms.base)},
                                {"lights", lights_json(v.terms.lights, in.light_world_positions)}});
        out["vertices"] = vertices;
    }
    return out.dump(2) + "\n";
}

}  // namespace phonglab
