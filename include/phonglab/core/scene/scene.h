// A scene: everything phonglab draws, as the scene file describes it (docs/scene-file.md).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/model/camera.h"
#include "phonglab/core/model/lighting.h"
#include "phonglab/core/model/mesh.h"
#include "phonglab/core/model/orbit.h"

namespace phonglab {

enum class Shape { egg, sphere };
// Phong shading (the interpolated normal), Gouraud, or the true surface's point and normal on each
// fragment's view ray (core/model/surface_step.h).
enum class ShadingRate { fragment, vertex, surface };

// "tessellation": "auto": N chosen for the output size (auto_tessellation.h resolves it).
inline constexpr int kAutoTessellation = 0;

// Both shapes' settings are kept, so switching the shape and back loses nothing.
struct ObjectSettings {
    Shape shape = Shape::egg;
    int tessellation = kAutoTessellation;    // egg: N of the (N+1)×(N+1) grid, or kAutoTessellation
    NormalMode normals = NormalMode::fixed;  // egg: raw (lab 4.5) or fixed (lab 5.0)
    double radius = 3.0;                     // sphere, gluSphere's parameters
    int slices = 10;
    int stacks = 10;

    bool operator==(const ObjectSettings&) const = default;
};

// A light as the user sets it: its colours, where it sits on its orbit around the origin (world
// space) and how it fades.
struct SceneLight {
    glm::dvec3 ambient{0.0};
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
    Orbit orbit;
    Attenuation attenuation;

    bool operator==(const SceneLight&) const = default;
};

struct LightingSettings {
    LightingModelSettings model;
    ShadingRate shading = ShadingRate::fragment;

    bool operator==(const LightingSettings&) const = default;
};

struct Overlays {
    bool normals = false;
    double normal_length = 1.0;
    bool light_markers = true;

    bool operator==(const Overlays&) const = default;
};

struct Scene {
    Camera camera;
    glm::dvec3 background{0.0};
    ObjectSettings object;
    Material material;
    LightingSettings lighting;
    std::vector<SceneLight> lights;  // at most kMaxLights
    Overlays overlays;
    // Samples per pixel: on the GPU a multisample framebuffer of that many samples, resolved to one
    // colour per pixel; on the exact backend that many rays per pixel, averaged. 1: one sample at the
    // pixel centre. Which counts a backend offers is its own (docs/antialiasing.md).
    int samples = 1;

    bool operator==(const Scene&) const = default;
};

// Lab 5 finished: the egg with fixed normals under the seed's yellow light and a second, blue light
// on the other side of the egg.
Scene default_scene();

// The scene file's word for a shading rate: "fragment", "vertex" or "surface".
const char* shading_rate_name(ShadingRate rate);
// The same in a phrase: "per fragment", "per vertex" or "on the surface".
const char* shading_rate_phrase(ShadingRate rate);

// The light's world-space position: its orbit around the origin.
glm::dvec3 light_position(const SceneLight& light);

}  // namespace phonglab
