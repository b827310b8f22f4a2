// The default scene (lab 5 finished) and where a scene's lights sit.
#include "phonglab/core/scene/scene.h"

namespace phonglab {
namespace {

// The seed's yellow light. Not at the seed's θ = 90°, φ = 0: that is the camera's own position, and
// the light's marker would fill the view.
SceneLight yellow_light() {
    SceneLight light;
    light.ambient = {0.1, 0.1, 0.0};
    light.diffuse = {0.8, 0.8, 0.0};
    light.specular = {1.0, 1.0, 1.0};
    light.orbit = {10.0, 60.0, 20.0};
    light.attenuation = {1.0, 0.05, 0.001};
    return light;
}

// A blue light on the other side of the egg, below the equator where the yellow one is above it.
SceneLight blue_light() {
    SceneLight light = yellow_light();
    light.ambient = {0.0, 0.0, 0.1};
    light.diffuse = {0.2, 0.4, 1.0};
    light.orbit = {10.0, 150.0, -20.0};
    return light;
}

}  // namespace

Scene default_scene() {
    Scene scene;
    // Twice the seed's viewer distance: from (0, 0, 10) both lights, on their radius-10 orbits, would be
    // outside the 70° view, and so would their markers.
    scene.camera = Camera{{0.0, 0.0, 20.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 70.0, 0.1, 300.0};
    scene.background = {0.0, 0.0, 0.0};
    scene.object = ObjectSettings{Shape::egg, kAutoTessellation, NormalMode::fixed, 3.0, 10, 10};
    scene.material = Material{{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 20.0};
    scene.lighting.model =
        LightingModelSettings{LightingModel::phong, AttenuationDistance::light, {0.2, 0.2, 0.2}};
    scene.lighting.shading = ShadingRate::fragment;
    scene.lights = {yellow_light(), blue_light()};
    scene.overlays = Overlays{false, 1.0, true};
    return scene;
}

glm::dvec3 light_position(const SceneLight& light) {
    return orbit_offset(light.orbit);
}

namespace {

// Each shading rate's word in the scene file and its phrase in the reports.
struct ShadingRateWords {
    ShadingRate rate;
    const char* name;
    const char* phrase;
};
constexpr ShadingRateWords kShadingRateWords[] = {{ShadingRate::fragment, "fragment", "per fragment"},
                                                  {ShadingRate::vertex, "vertex", "per vertex"},
                                                  {ShadingRate::surface, "surface", "on the surface"}};

const ShadingRateWords& words_of(ShadingRate rate) {
    for (const ShadingRateWords& words : kShadingRateWords)
        if (words.rate == rate) return words;
    return kShadingRateWords[0];
}

}  // namespace

const char* shading_rate_name(ShadingRate rate) { return words_of(rate).name; }
const char* shading_rate_phrase(ShadingRate rate) { return words_of(rate).phrase; }

}  // namespace phonglab
