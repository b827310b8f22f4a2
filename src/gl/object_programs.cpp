#include "phonglab/gl/object_programs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_api.h"
#include "phonglab/core/model/lines.h"
#include "shader_program.h"
#include "shaders/lighting_glsl.h"
#include "shaders/line_frag.h"
#include "shaders/line_vert.h"
#include "shaders/object_frag.h"
#include "shaders/object_vert.h"

namespace phonglab::gl {
namespace {

void set_vec3(GLint location, glm::dvec3 v) {
    glUniform3fv(location, 1, glm::value_ptr(glm::vec3(v)));
}

// Uniform locations of one lit-object program, looked up once after linking.
struct ObjectUniforms {
    struct Light {
        GLint position, ambient, diffuse, specular, constant, linear, quadratic;
    };
    GLint model_view, normal_matrix, projection;
    GLint material_ambient, material_diffuse, material_specular, material_shininess;
    GLint light_count;
    Light lights[kMaxLights];
    GLint model, attenuation_distance, global_ambient, term, term_scale;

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
            lights[i] = {at(light + "position"),
                         at(light + "ambient"),
                         at(light + "diffuse"),
                         at(light + "specular"),
                         at(light + "attenuation.constant"),
                         at(light + "attenuation.linear"),
                         at(light + "attenuation.quadratic")};
        }
        model = at("lighting.model");
        attenuation_distance = at("lighting.attenuation_distance");
        global_ambient = at("lighting.global_ambient");
        term = at("lighting.term");
        term_scale = at("lighting.term_scale");
    }
};

struct ObjectProgram {
    GLuint id = 0;
    ObjectUniforms uniforms;
    explicit ObjectProgram(GLuint program) : id(program), uniforms(program) {}
};

std::size_t index_of(const ProgramKey& key) {
    std::size_t by_rate = key.rate == ShadingRate::vertex ? 1u : 0u;
    if (key.generic) return 4 * (kMaxLights + 1) + by_rate;
    return (2 * by_rate + (key.model == LightingModel::phong ? 0u : 1u)) * (kMaxLights + 1) +
           static_cast<std::size_t>(key.lights);
}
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

#if PHONGLAB_GLES
// WEBGL_multi_draw, which emscripten enables where the browser has it: the hundreds of ranges of a
// frame in one call, where a call each costs WebGL's validation every time.
bool webgl_multi_draw() {
    static const bool offered = [] {
        const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
        return extensions && std::string(extensions).find("WEBGL_multi_draw") != std::string::npos;
    }();
    return offered;
}
#endif

void set_vertex_layout() {
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(kNormalLocation);
    glVertexAttribPointer(kNormalLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
}

}  // namespace

void load_gl(GlLoader loader) {
#if PHONGLAB_GLES
    (void)loader;  // emscripten links the OpenGL ES entry points: nothing to load
    const char* offered = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (!offered || std::string(offered).rfind("OpenGL ES 3", 0) != 0)
        throw GlError(std::string("OpenGL ES 3.0 (WebGL 2) is required; this context offers ") +
                      (offered ? offered : "an unknown version"));
#else
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0) throw GlError("cannot load OpenGL: the context offers no usable GL entry points");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        const char* offered = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        throw GlError(std::string("OpenGL 3.3 core is required; this context offers ") +
                      (offered ? offered : "an unknown version"));
    }
#endif
}

// ---- GpuMesh ----

GpuMesh::GpuMesh() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(1, &ebo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const Mesh& mesh) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    set_vertex_layout();
    count_ = static_cast<GLsizei>(mesh.indices.size());
    indexed_ = true;
}

void GpuMesh::upload_corners(const std::vector<Vertex>& corners) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(Vertex)), corners.data(),
                 GL_STATIC_DRAW);
    set_vertex_layout();
    count_ = static_cast<GLsizei>(corners.size());
    indexed_ = false;
}

void GpuMesh::upload_lines(const std::vector<glm::vec3>& points) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(glm::vec3)), points.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    count_ = static_cast<GLsizei>(points.size());
    indexed_ = false;
}

void GpuMesh::draw_triangles() const {
    glBindVertexArray(vao_);
    if (indexed_)
        glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    else
        glDrawArrays(GL_TRIANGLES, 0, count_);
}

void GpuMesh::draw_ranges(const std::vector<IndexRange>& ranges) const {
    std::vector<GLsizei> counts;
    std::vector<const void*> offsets;
    for (const IndexRange& range : ranges) {
        counts.push_back(static_cast<GLsizei>(range.index_count));
        offsets.push_back(
            reinterpret_cast<const void*>(std::uintptr_t{range.first_index} * sizeof(std::uint32_t)));
    }
    glBindVertexArray(vao_);
#if PHONGLAB_GLES  // OpenGL ES 3.0 has no glMultiDrawElements: WebGL's where offered, else a call a range
    if (webgl_multi_draw()) {
        glMultiDrawElementsWEBGL(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                 static_cast<GLsizei>(ranges.size()));
        return;
    }
    for (std::size_t i = 0; i < ranges.size(); ++i)
        glDrawElements(GL_TRIANGLES, counts[i], GL_UNSIGNED_INT, offsets[i]);
#else
    glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                        static_cast<GLsizei>(ranges.size()));
#endif
}

void GpuMesh::draw_lines() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_LINES, 0, count_);
}

// ---- ObjectPrograms ----

struct ObjectPrograms::Programs {
    std::vector<std::optional<ObjectProgram>> by_key{kObjectPrograms};  // by index_of(key)

    const ObjectProgram& get(const ProgramKey& key) {
        std::optional<ObjectProgram>& program = by_key[index_of(key)];
        if (!program) program.emplace(link_object_program(key));
        return *program;
    }
};

ObjectPrograms::ObjectPrograms(const std::vector<ProgramKey>& now) : programs_(std::make_unique<Programs>()) {
    for (const ProgramKey& key : now) programs_->get(key);
}

ObjectPrograms::~ObjectPrograms() {
    for (const std::optional<ObjectProgram>& program : programs_->by_key)
        if (program) glDeleteProgram(program->id);
}

void ObjectPrograms::use(const ProgramKey& key, const Scene& scene, const FrameSetup& frame) {
    const ObjectProgram& program = programs_->get(key);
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
    glUniform1i(u.term, static_cast<int>(settings.term));  // LightingTerm's order is the shader's TERM_*
    glUniform1f(u.term_scale, static_cast<float>(settings.term_scale));
}

// ---- LineProgram ----

LineProgram::LineProgram() {
    program_ =
        link_program("lines", shader_source({}, {line_vert_source}), shader_source({}, {line_frag_source}));
    model_view_projection_ = uniform_location(program_, "model_view_projection");
    colour_ = uniform_location(program_, "colour");
}

LineProgram::~LineProgram() {
    glDeleteProgram(program_);
}

void LineProgram::use(const glm::dmat4& model_view_projection, glm::dvec3 colour) const {
    glUseProgram(program_);
    glUniformMatrix4fv(model_view_projection_, 1, GL_FALSE, glm::value_ptr(glm::mat4(model_view_projection)));
    set_vec3(colour_, colour);
}

// ---- Overlays ----

// The selected marker's ring: a circle of unit radius in the xy plane, turned to face the eye.
std::vector<glm::vec3> unit_circle_lines() {
    constexpr int kSegments = 48;
    std::vector<glm::vec3> lines;
    for (int i = 0; i < kSegments; ++i)
        for (int end : {i, i + 1}) {
            double angle = 2.0 * glm::pi<double>() * end / kSegments;
            lines.emplace_back(std::cos(angle), std::sin(angle), 0.0f);
        }
    return lines;
}

Overlays::Overlays() {
    marker_.upload_lines(wire_sphere_lines(kMarkerRadius, kMarkerSlices, kMarkerStacks));
    ring_.upload_lines(unit_circle_lines());
}

bool Overlays::update(const Scene& scene, const Mesh& mesh, bool mesh_changed) {
    if (scene.overlays.normals && (mesh_changed || uploaded_normal_length_ != scene.overlays.normal_length)) {
        normal_lines_.upload_lines(normal_lines(mesh, static_cast<float>(scene.overlays.normal_length)));
        uploaded_normal_length_ = scene.overlays.normal_length;
        return true;
    }
    if (mesh_changed) uploaded_normal_length_ = -1.0;  // stale: rebuilt when the lines are next shown
    return false;
}

void Overlays::draw(const LineProgram& lines, const Scene& scene, const FrameSetup& frame, int width,
                    int height, const MarkerStyle& style) const {
    glm::dmat4 view_projection = frame.projection * frame.view;
    if (scene.overlays.normals) {
        lines.use(view_projection, kNormalLineColour);
        normal_lines_.draw_lines();
    }
    if (scene.overlays.light_markers && style.for_viewer)
        draw_hidden_markers(lines, view_projection, scene, frame);
    if (scene.overlays.light_markers)
        for (std::size_t i = 0; i < frame.marker_centres.size(); ++i)
            draw_marker(lines, view_projection * glm::translate(glm::dmat4(1.0), frame.marker_centres[i]),
                        frame.marker_colours[i], scene.background, style, {width, height});
    if (scene.overlays.light_markers && style.for_viewer && style.selected >= 0 &&
        style.selected < static_cast<int>(frame.marker_centres.size()))
        draw_ring(lines, view_projection, frame, static_cast<std::size_t>(style.selected), {width, height});
    glBindVertexArray(0);
}

// The selected light's ring: a circle facing the eye around its marker, of radius
// kSelectedRingRadius, two pixels wide in the marker's colour halfway to white, inside a one-pixel
// rim that sets it off the object; drawn over everything, so that the selected light is found even
// behind the egg. The marker itself is drawn as every other one is: a ring reads as a selection
// where a thickened wire sphere read as a solid blob.
void Overlays::draw_ring(const LineProgram& lines, const glm::dmat4& view_projection, const FrameSetup& frame,
                         std::size_t selected, glm::ivec2 size) const {
    // The view's rows are the eye's right, up and backward axes in world space.
    glm::dmat4 facing(1.0);
    for (int axis = 0; axis < 3; ++axis)
        facing[axis] = glm::dvec4(frame.view[0][axis], frame.view[1][axis], frame.view[2][axis], 0.0);
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), frame.marker_centres[selected]) * facing *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(kSelectedRingRadius));
    glm::dvec3 colour = 0.5 * (frame.marker_colours[selected] + glm::dvec3(1.0));
    double luminance = glm::dot(colour, glm::dvec3(0.2126, 0.7152, 0.0722));
    glm::dvec3 rim(luminance > 0.5 ? 0.0 : 1.0);
    auto shifted = [&](int dx, int dy) {  // dx pixels: clip x += dx · 2/width · w
        glm::dmat4 shift(1.0);
        shift[3][0] = 2.0 * dx / size.x;
        shift[3][1] = 2.0 * dy / size.y;
        return shift * view_projection * model;
    };
    glDisable(GL_DEPTH_TEST);
    for (int pass = 0; pass < 2; ++pass) {
        int low = pass == 0 ? -1 : 0, high = pass == 0 ? 2 : 1;
        for (int dy = low; dy <= high; ++dy)
            for (int dx = low; dx <= high; ++dx) {
                lines.use(shifted(dx, dy), pass == 0 ? rim : colour);
                ring_.draw_lines();
            }
    }
    glEnable(GL_DEPTH_TEST);
}

// The parts of the markers the object hides, for the viewer: drawn where the object is nearer
// (the depth test passes where the marker is farther than what is there), halfway to the background
// colour and without writing depth, so that a light behind the object is still seen, and seen behind.
void Overlays::draw_hidden_markers(const LineProgram& lines, const glm::dmat4& view_projection,
                                   const Scene& scene, const FrameSetup& frame) const {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    for (std::size_t i = 0; i < frame.marker_centres.size(); ++i) {
        lines.use(view_projection * glm::translate(glm::dmat4(1.0), frame.marker_centres[i]),
                  0.5 * (frame.marker_colours[i] + scene.background));
        marker_.draw_lines();
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

// A light marker; for the viewer, one hard to tell from the background is drawn again shifted by
// whole pixels (a shift of dx pixels is clip x += dx · 2/width · w): first the outline, without
// writing depth, then the marker itself.
void Overlays::draw_marker(const LineProgram& lines, const glm::dmat4& model_view_projection,
                           glm::dvec3 colour, glm::dvec3 background, const MarkerStyle& style,
                           glm::ivec2 size) const {
    auto draw_at = [&](const glm::dmat4& mvp, glm::dvec3 c) {
        lines.use(mvp, c);
        marker_.draw_lines();
    };
    bool faint = glm::length(colour - background) < 0.25;  // hard to tell from the background
    if (!style.for_viewer || !faint) return draw_at(model_view_projection, colour);
    auto shifted = [&](int dx, int dy) {
        glm::dmat4 shift(1.0);
        shift[3][0] = 2.0 * dx / size.x;
        shift[3][1] = 2.0 * dy / size.y;
        return shift * model_view_projection;
    };
    constexpr int rim = 1;
    double luminance = glm::dot(colour, glm::dvec3(0.2126, 0.7152, 0.0722));
    glm::dvec3 outline(luminance > 0.5 ? 0.0 : 1.0);
    glDepthMask(GL_FALSE);
    for (int dy = -rim; dy <= rim; ++dy)
        for (int dx = -rim; dx <= rim; ++dx) draw_at(shifted(dx, dy), outline);
    glDepthMask(GL_TRUE);
    draw_at(model_view_projection, colour);
}

// ---- the frame ----

void begin_frame(const Scene& scene, int width, int height) {
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glm::vec3 background(scene.background);
    glClearColor(background.x, background.y, background.z, 0.0f);  // alpha 0: not covered
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void cull_back_faces(bool on) {
    if (on)
        glEnable(GL_CULL_FACE);
    else
        glDisable(GL_CULL_FACE);
}

// Up to kClusters runs of at least kMinTriangles: small patches cull close to what GL's own test
// would (at N = 256, 43 % of the indices are sent, against 36 % front-facing), while testing them
// all stays near 0.1 ms a frame.
std::size_t cluster_size(const Mesh& mesh) {
    constexpr std::size_t kClusters = 1024, kMinTriangles = 32;
    return std::max((mesh.triangle_count() + kClusters - 1) / kClusters, kMinTriangles);
}

void finish() {
    glFinish();
}

Image read_pixels(int width, int height) {
    Image image(width, height);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows run bottom to top, images' top to bottom: turned over in place, not through a copy
    // of the whole image (a gigabyte at the largest size render takes).
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
    return image;
}

}  // namespace phonglab::gl
