#include "phonglab/gl/object_programs.h"

#include <cstddef>
#include <optional>
#include <string>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "phonglab/core/model/egg.h"

#include "gl/gl_api.h"
#include "gl/shader_program.h"
#include "shaders/lighting_glsl.h"
#include "shaders/object_frag.h"
#include "shaders/object_vert.h"
#include "shaders/ray_cast_frag.h"
#include "shaders/ray_cast_vert.h"
#include "shaders/surface_glsl.h"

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
    GLint model, attenuation_distance, global_ambient, term, term_scale;
    GLint surface_shape, surface_sphere_radius, surface_raw_normals, surface_eye_to_object, surface_object_to_eye;
    GLint box_half_size;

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
        surface_shape = at("surface.shape");  // -1, and ignored by glUniform, outside the surface rate
        surface_sphere_radius = at("surface.sphere_radius");
        surface_raw_normals = at("surface.raw_normals");
        surface_eye_to_object = at("surface.eye_to_object");
        surface_object_to_eye = at("surface.object_to_eye");
        box_half_size = at("box_half_size");
    }
};

struct ObjectProgram {
    GLuint id = 0;
    ObjectUniforms uniforms;
    explicit ObjectProgram(GLuint program) : id(program), uniforms(program) {}
};

constexpr std::size_t kShadingRates = 3;

// The ray-cast after the three rates, as if a fourth: its programs never collide with theirs.
std::size_t index_of(const ProgramKey& key) {
    auto by_rate = key.ray_cast ? kShadingRates : static_cast<std::size_t>(key.rate);
    if (key.generic) return 2 * (kShadingRates + 1) * (kMaxLights + 1) + by_rate;
    return (2 * by_rate + (key.model == LightingModel::phong ? 0u : 1u)) * (kMaxLights + 1) +
           static_cast<std::size_t>(key.lights);
}
constexpr std::size_t kObjectPrograms = 2 * (kShadingRates + 1) * (kMaxLights + 1) + kShadingRates + 1;

GLuint link_object_program(const ProgramKey& key) {
    bool per_vertex = key.rate == ShadingRate::vertex, phong = key.model == LightingModel::phong;
    bool on_surface = key.rate == ShadingRate::surface;
    std::vector<std::string> defines = {std::string("SHADE_PER_VERTEX ") + (per_vertex ? "1" : "0"),
                                        std::string("SHADE_ON_SURFACE ") + (on_surface ? "1" : "0")};
    std::string name = std::string("object, ") + (key.ray_cast ? "ray-cast" : shading_rate_phrase(key.rate)) + ", ";
    if (key.generic) {
        name += "any model, any number of lights";
    } else {
        defines.push_back(std::string("ONLY_LIGHTING_MODEL ") + (phong ? "0" : "1"));
        defines.push_back("LIGHT_COUNT " + std::to_string(key.lights));
        name += (phong ? "phong, " : "fixed-function, ") + std::to_string(key.lights) + " lights";
    }
    if (key.ray_cast)
        return link_program(name.c_str(), shader_source(defines, {ray_cast_vert_source}),
                            shader_source(defines, {lighting_glsl_source, surface_glsl_source, ray_cast_frag_source}));
    return link_program(name.c_str(), shader_source(defines, {lighting_glsl_source, object_vert_source}),
                        shader_source(defines, {lighting_glsl_source, surface_glsl_source, object_frag_source}));
}

}  // namespace

glm::dvec3 ray_cast_box_half_size(const ObjectSettings& object) {
    glm::dvec3 box = object.shape == Shape::egg ? glm::dvec3(kEggBoundingRadius, kEggHalfHeight, kEggBoundingRadius)
                                                : glm::dvec3(object.radius);
    return 1.001 * box;
}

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
    const ObjectSettings& object = scene.object;
    glUniform1i(u.surface_shape, object.shape == Shape::egg ? 0 : 1);
    glUniform1f(u.surface_sphere_radius, static_cast<float>(object.radius));
    glUniform1i(u.surface_raw_normals, object.normals == NormalMode::raw ? 1 : 0);
    if (u.surface_eye_to_object >= 0)  // the surface rate's and the ray-cast's programs only
        glUniformMatrix4fv(u.surface_eye_to_object, 1, GL_FALSE, glm::value_ptr(glm::mat4(glm::inverse(frame.view))));
    glUniformMatrix3fv(u.surface_object_to_eye, 1, GL_FALSE, glm::value_ptr(glm::mat3(glm::dmat3(frame.view))));
    set_vec3(u.box_half_size, ray_cast_box_half_size(object));
}

}  // namespace phonglab::gl
