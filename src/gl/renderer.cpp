#include "phonglab/gl/renderer.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "phonglab/core/auto_tessellation.h"
#include "phonglab/core/frame.h"
#include "phonglab/core/lines.h"
#include "phonglab/core/triangle_clusters.h"
#include "shader_program.h"
#include "shaders/lighting_glsl.h"
#include "shaders/line_frag.h"
#include "shaders/line_vert.h"
#include "shaders/object_frag.h"
#include "shaders/object_vert.h"

namespace phonglab::gl {
namespace {

// Uniform locations of one lit-object program, looked up once after linking.
struct ObjectUniforms {
    struct Light {
        GLint position, ambient, diffuse, specular, constant, linear, quadratic;
    };
    GLint model_view, normal_matrix, projection;
    GLint material_ambient, material_diffuse, material_specular, material_shininess;
    GLint light_count;
    Light lights[kMaxLights];
    GLint model, attenuation_distance, global_ambient;

    explicit ObjectUniforms(GLuint program) {
        auto at = [program](const std::string& name) { return uniform_location(program, name); };
        model_view = at("model_view");
        normal_matrix = at("normal_matrix");
        projection = at("projection");
        material_ambient = at("material.ambient");
        material_diffuse = at("material.diffuse");
        material_specular = at("material.specular");
        material_shininess = at("material.shininess");
        light_count = at("light_count");
        for (int i = 0; i < kMaxLights; ++i) {
            std::string light = "lights[" + std::to_string(i) + "].";
            lights[i] = {at(light + "position"),          at(light + "ambient"),
                         at(light + "diffuse"),           at(light + "specular"),
                         at(light + "attenuation.constant"), at(light + "attenuation.linear"),
                         at(light + "attenuation.quadratic")};
        }
        model = at("lighting.model");
        attenuation_distance = at("lighting.attenuation_distance");
        global_ambient = at("lighting.global_ambient");
    }
};

struct ObjectProgram {
    GLuint id = 0;
    ObjectUniforms uniforms;
    explicit ObjectProgram(GLuint program) : id(program), uniforms(program) {}
};

// One program per shading rate, lighting model and number of lights: llvmpipe runs both sides of a
// branch under a mask and gathers from a uniform array indexed by a variable, so a program built for
// one model and a fixed count (the loop unrolled, the array indexed by constants) leaves out what
// the scene does not need instead of paying for it on every fragment. The generic program per rate
// (DrawOptions::one_program) is what a renderer with one shader for every scene pays.
struct ProgramKey {
    ShadingRate rate;
    LightingModel model;
    int lights;  // 0 … kMaxLights
    bool generic = false;  // model and light count uniforms read at run time; `model` and `lights` unused

    std::size_t index() const {
        std::size_t by_rate = rate == ShadingRate::vertex ? 1u : 0u;
        if (generic) return 4 * (kMaxLights + 1) + by_rate;
        return (2 * by_rate + (model == LightingModel::phong ? 0u : 1u)) * (kMaxLights + 1) +
               static_cast<std::size_t>(lights);
    }
};
constexpr std::size_t kObjectPrograms = 4 * (kMaxLights + 1) + 2;

GLuint link_object_program(const ProgramKey& key) {
    bool per_vertex = key.rate == ShadingRate::vertex, phong = key.model == LightingModel::phong;
    std::vector<std::string> defines = {std::string("SHADE_PER_VERTEX ") + (per_vertex ? "1" : "0")};
    std::string name = std::string("object, per ") + (per_vertex ? "vertex, " : "fragment, ");
    if (key.generic) {
        name += "any model, any number of lights";
    } else {
        defines.push_back(std::string("ONLY_LIGHTING_MODEL ") + (phong ? "0" : "1"));
        defines.push_back("LIGHT_COUNT " + std::to_string(key.lights));
        name += (phong ? "phong, " : "fixed-function, ") + std::to_string(key.lights) + " lights";
    }
    return link_program(name.c_str(), shader_source(defines, {lighting_glsl_source, object_vert_source}),
                        shader_source(defines, {lighting_glsl_source, object_frag_source}));
}

void set_vec3(GLint location, glm::dvec3 v) { glUniform3fv(location, 1, glm::value_ptr(glm::vec3(v))); }

// A vertex array with its buffers; the index buffer is optional (lines have none).
struct GpuBuffers {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei count = 0;  // indices, or vertices when there is no index buffer

    void create() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glGenBuffers(1, &ebo);
    }
    void destroy() {
        glDeleteBuffers(1, &ebo);
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
    }
};

void set_vertex_layout() {
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(kNormalLocation);
    glVertexAttribPointer(kNormalLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
}

void upload_mesh(GpuBuffers& buffers, const Mesh& mesh) {
    glBindVertexArray(buffers.vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    set_vertex_layout();
    buffers.count = static_cast<GLsizei>(mesh.indices.size());
}

// The mesh as its triangles' corners, three vertices per triangle and no index buffer, in the order
// of their first vertex: for the egg, row by row around the axis, as a plain loop over the grid (the
// lab's) emits them, not phonglab's patch order. Without culling the order decides how many back
// faces are shaded before the front faces hide them, so the plain renderer keeps the plain order.
std::vector<Vertex> corners_of(const Mesh& mesh) {
    std::vector<std::size_t> triangles(mesh.triangle_count());
    for (std::size_t t = 0; t < triangles.size(); ++t) triangles[t] = t;
    auto first_vertex = [&](std::size_t t) {
        return std::min({mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]});
    };
    std::stable_sort(triangles.begin(), triangles.end(),
                     [&](std::size_t a, std::size_t b) { return first_vertex(a) < first_vertex(b); });
    std::vector<Vertex> corners;
    corners.reserve(mesh.indices.size());
    for (std::size_t t : triangles)
        for (int k = 0; k < 3; ++k) corners.push_back(mesh.vertices[mesh.indices[3 * t + k]]);
    return corners;
}

void upload_corners(GpuBuffers& buffers, const std::vector<Vertex>& corners) {
    glBindVertexArray(buffers.vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(Vertex)), corners.data(),
                 GL_STATIC_DRAW);
    set_vertex_layout();
    buffers.count = static_cast<GLsizei>(corners.size());
}

void upload_lines(GpuBuffers& buffers, const std::vector<glm::vec3>& points) {
    glBindVertexArray(buffers.vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(glm::vec3)), points.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    buffers.count = static_cast<GLsizei>(points.size());
}

}  // namespace

struct Renderer::State {
    std::vector<std::optional<ObjectProgram>> object_programs{kObjectPrograms};  // by ProgramKey::index(), linked when first drawn
    GLuint line_program = 0;
    GLint line_mvp = -1, line_colour = -1;

    GpuBuffers object, normal_lines, marker;
    std::vector<TriangleCluster> clusters;  // of the uploaded object's index buffer
    GpuBuffers object_corners;  // the object unindexed (DrawOptions::indexed false), filled when first drawn
    std::vector<Vertex> corners;  // what object_corners holds
    bool has_mesh = false, has_corners = false;
    TessellationResolver resolver;
    ObjectSettings uploaded_object;  // resolved: never "auto"
    DrawOptions options;
    MarkerStyle marker_style;
    double uploaded_normal_length = -1.0;
    Mesh mesh;  // kept for rebuilding the normal lines when only their length changes
    std::size_t uploads = 0;
    std::size_t sent_indices = 0;  // the object's indices (or corners) sent in the last frame

    State() {
        // The default scene's programs now, so a broken shader fails here and not mid-frame.
        const Scene defaults = default_scene();
        for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex})
            object_program({rate, defaults.lighting.model.model, static_cast<int>(defaults.lights.size())});
        line_program = link_program("lines", shader_source({}, {line_vert_source}), shader_source({}, {line_frag_source}));
        line_mvp = uniform_location(line_program, "model_view_projection");
        line_colour = uniform_location(line_program, "colour");
        object.create();
        object_corners.create();
        normal_lines.create();
        marker.create();
        upload_lines(marker, wire_sphere_lines(kMarkerRadius, kMarkerSlices, kMarkerStacks));
    }
    ~State() {
        marker.destroy();
        normal_lines.destroy();
        object_corners.destroy();
        object.destroy();
        glDeleteProgram(line_program);
        for (const std::optional<ObjectProgram>& program : object_programs)
            if (program) glDeleteProgram(program->id);
    }

    const ObjectProgram& object_program(const ProgramKey& key) {
        std::optional<ObjectProgram>& program = object_programs[key.index()];
        if (!program) program.emplace(link_object_program(key));
        return *program;
    }

    // Rebuilds and uploads only what the scene changed since the last frame (and, with
    // upload_every_frame, sends the object's mesh again, as a renderer without buffers on the GPU does).
    void update_meshes(const Scene& scene, int width, int height) {
        const ObjectSettings& resolved = resolver.resolve(scene, width, height);
        bool mesh_changed = !has_mesh || !same_mesh(uploaded_object, resolved);
        if (mesh_changed) {
            mesh = build_object_mesh(resolved);
            clusters = triangle_clusters(mesh, cluster_size(mesh));
            uploaded_object = resolved;
            has_mesh = true;
            has_corners = false;
        }
        if (mesh_changed || (options.upload_every_frame && options.indexed)) {
            upload_mesh(object, mesh);
            ++uploads;
        }
        if (!options.indexed && (!has_corners || options.upload_every_frame)) {
            if (!has_corners) corners = corners_of(mesh);
            upload_corners(object_corners, corners);
            has_corners = true;
            ++uploads;
        }
        if (scene.overlays.normals && (mesh_changed || uploaded_normal_length != scene.overlays.normal_length)) {
            upload_lines(normal_lines, normal_lines_of(scene));
            uploaded_normal_length = scene.overlays.normal_length;
            ++uploads;
        } else if (mesh_changed) {
            uploaded_normal_length = -1.0;  // stale: rebuild when the lines are next shown
        }
    }

    std::vector<glm::vec3> normal_lines_of(const Scene& scene) const {
        return phonglab::normal_lines(mesh, static_cast<float>(scene.overlays.normal_length));
    }

    // The object in one colour through the line program (position only, no lighting).
    void draw_object_flat(const Scene& scene, const FrameSetup& frame) {
        glUseProgram(line_program);
        glUniformMatrix4fv(line_mvp, 1, GL_FALSE, glm::value_ptr(glm::mat4(frame.projection * frame.view)));
        set_vec3(line_colour, scene.material.diffuse);
        draw_object_triangles(scene);
    }

    // Up to kClusters runs of at least kMinTriangles: small patches cull close to what GL's own test
    // would (at N = 256, 43 % of the indices are sent, against 36 % front-facing), while testing them
    // all stays near 0.1 ms a frame.
    static std::size_t cluster_size(const Mesh& mesh) {
        constexpr std::size_t kClusters = 1024, kMinTriangles = 32;
        return std::max((mesh.triangle_count() + kClusters - 1) / kClusters, kMinTriangles);
    }

    void draw_object_triangles(const Scene& scene) {
        if (!options.indexed) {
            if (options.cull_back_faces) glEnable(GL_CULL_FACE);
            glBindVertexArray(object_corners.vao);
            glDrawArrays(GL_TRIANGLES, 0, object_corners.count);
            glDisable(GL_CULL_FACE);
            sent_indices = static_cast<std::size_t>(object_corners.count);
            return;
        }
        glBindVertexArray(object.vao);
        sent_indices = static_cast<std::size_t>(object.count);
        if (!options.cull_back_faces) {
            glDrawElements(GL_TRIANGLES, object.count, GL_UNSIGNED_INT, nullptr);
            return;
        }
        glEnable(GL_CULL_FACE);  // the meshes are wound counter-clockwise seen from outside
        if (options.cull_clusters) {
            std::vector<IndexRange> ranges = front_ranges(clusters, scene.camera.eye);  // the model matrix is the identity
            std::vector<GLsizei> counts;
            std::vector<const void*> offsets;
            for (const IndexRange& range : ranges) {
                counts.push_back(static_cast<GLsizei>(range.index_count));
                offsets.push_back(reinterpret_cast<const void*>(std::uintptr_t{range.first_index} * sizeof(std::uint32_t)));
            }
            sent_indices = 0;
            for (GLsizei count : counts) sent_indices += static_cast<std::size_t>(count);
            glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                static_cast<GLsizei>(ranges.size()));
        } else {
            glDrawElements(GL_TRIANGLES, object.count, GL_UNSIGNED_INT, nullptr);
        }
        glDisable(GL_CULL_FACE);
    }

    void draw_object(const Scene& scene, const FrameSetup& frame) {
        if (options.flat_colour) return draw_object_flat(scene, frame);
        ProgramKey key{scene.lighting.shading, scene.lighting.model.model, static_cast<int>(frame.lights.size()),
                       options.one_program};
        const ObjectProgram& program = object_program(key);
        const ObjectUniforms& u = program.uniforms;
        glUseProgram(program.id);
        glUniformMatrix4fv(u.model_view, 1, GL_FALSE, glm::value_ptr(glm::mat4(frame.view)));
        glUniformMatrix3fv(u.normal_matrix, 1, GL_FALSE, glm::value_ptr(glm::mat3(glm::dmat3(frame.view))));
        glUniformMatrix4fv(u.projection, 1, GL_FALSE, glm::value_ptr(glm::mat4(frame.projection)));
        const Material& m = scene.material;
        set_vec3(u.material_ambient, m.ambient);
        set_vec3(u.material_diffuse, m.diffuse);
        set_vec3(u.material_specular, m.specular);
        glUniform1f(u.material_shininess, static_cast<float>(m.shininess));
        glUniform1i(u.light_count, static_cast<GLint>(frame.lights.size()));
        for (std::size_t i = 0; i < frame.lights.size(); ++i) {
            const PointLight& light = frame.lights[i];
            const ObjectUniforms::Light& at = u.lights[i];
            set_vec3(at.position, light.position);
            set_vec3(at.ambient, light.ambient);
            set_vec3(at.diffuse, light.diffuse);
            set_vec3(at.specular, light.specular);
            glUniform1f(at.constant, static_cast<float>(light.attenuation.constant));
            glUniform1f(at.linear, static_cast<float>(light.attenuation.linear));
            glUniform1f(at.quadratic, static_cast<float>(light.attenuation.quadratic));
        }
        const LightingModelSettings& settings = scene.lighting.model;
        glUniform1i(u.model, settings.model == LightingModel::phong ? 0 : 1);
        glUniform1i(u.attenuation_distance, settings.attenuation_distance == AttenuationDistance::light ? 0 : 1);
        set_vec3(u.global_ambient, settings.global_ambient);
        draw_object_triangles(scene);
    }

    void draw_lines(const GpuBuffers& lines, const glm::dmat4& model_view_projection, glm::dvec3 colour) {
        glUniformMatrix4fv(line_mvp, 1, GL_FALSE, glm::value_ptr(glm::mat4(model_view_projection)));
        set_vec3(line_colour, colour);
        glBindVertexArray(lines.vao);
        glDrawArrays(GL_LINES, 0, lines.count);
    }

    // A light marker; for the viewer drawn again shifted by whole pixels (a shift of dx pixels is
    // clip x += dx · 2/width · w): first the outline, without writing depth, then the marker itself,
    // three pixels thick when selected.
    void draw_marker(const glm::dmat4& model_view_projection, glm::dvec3 colour, glm::dvec3 background,
                     bool selected, glm::ivec2 size) {
        bool faint = glm::length(colour - background) < 0.25;  // hard to tell from the background
        if (!marker_style.for_viewer || (!selected && !faint))
            return draw_lines(marker, model_view_projection, colour);
        auto shifted = [&](int dx, int dy) {
            glm::dmat4 shift(1.0);
            shift[3][0] = 2.0 * dx / size.x;
            shift[3][1] = 2.0 * dy / size.y;
            return shift * model_view_projection;
        };
        int core = selected ? 1 : 0, rim = core + 1;
        double luminance = glm::dot(colour, glm::dvec3(0.2126, 0.7152, 0.0722));
        glm::dvec3 outline(luminance > 0.5 ? 0.0 : 1.0);
        glDepthMask(GL_FALSE);
        for (int dy = -rim; dy <= rim; ++dy)
            for (int dx = -rim; dx <= rim; ++dx) draw_lines(marker, shifted(dx, dy), outline);
        glDepthMask(GL_TRUE);
        for (int dy = -core; dy <= core; ++dy)
            for (int dx = -core; dx <= core; ++dx)
                if (std::abs(dx) + std::abs(dy) <= core) draw_lines(marker, shifted(dx, dy), colour);
    }
};

Renderer::Renderer(GlLoader loader) {
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0) throw GlError("cannot load OpenGL: the context offers no usable GL entry points");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        const char* offered = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        throw GlError(std::string("OpenGL 3.3 core is required; this context offers ") +
                      (offered ? offered : "an unknown version"));
    }
    state_ = std::make_unique<State>();
}

Renderer::~Renderer() = default;

void Renderer::draw(const Scene& scene, int width, int height) {
    State& s = *state_;
    s.update_meshes(scene, width, height);
    FrameSetup frame = frame_setup(scene, width, height);

    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glm::vec3 background(scene.background);
    glClearColor(background.x, background.y, background.z, 0.0f);  // alpha 0: not covered
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    s.draw_object(scene, frame);

    glUseProgram(s.line_program);
    glm::dmat4 view_projection = frame.projection * frame.view;
    if (scene.overlays.normals) s.draw_lines(s.normal_lines, view_projection, kNormalLineColour);
    if (scene.overlays.light_markers)
        for (std::size_t i = 0; i < frame.marker_centres.size(); ++i)
            s.draw_marker(view_projection * glm::translate(glm::dmat4(1.0), frame.marker_centres[i]),
                          frame.marker_colours[i], scene.background,
                          static_cast<int>(i) == s.marker_style.selected, {width, height});
    glBindVertexArray(0);
}

Image Renderer::read_pixels(int width, int height) const {
    Image image(width, height);
    std::vector<std::uint8_t> bottom_up(image.rgba.size());
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)  // GL's rows run bottom to top; images run top to bottom
        std::copy_n(bottom_up.data() + (height - 1 - y) * row, row, image.rgba.data() + y * row);
    return image;
}

void Renderer::finish() const { glFinish(); }

void Renderer::set_draw_options(const DrawOptions& options) { state_->options = options; }

void Renderer::set_marker_style(const MarkerStyle& style) { state_->marker_style = style; }

int Renderer::drawn_tessellation() const { return state_->has_mesh ? state_->uploaded_object.tessellation : 0; }

std::size_t Renderer::mesh_uploads() const { return state_->uploads; }

std::size_t Renderer::object_indices_sent() const { return state_->sent_indices; }

int Renderer::max_target_size() const {
    GLint viewport[2] = {0, 0}, renderbuffer = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    return std::min({viewport[0], viewport[1], renderbuffer});
}

}  // namespace phonglab::gl
