// The sweep's random scenes: each parameter drawn over its whole valid range, with the ends of the
// ranges (shininess 0 and 1, attenuation 1e-6 and 1e6, colours 0 and 1, the camera at the closest
// distance scrolling allows) drawn on purpose, since that is where the float path and the
// estimate's assumptions give way first.
#include "phonglab/core/sweep/verification_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/model/camera.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

// splitmix64: the same numbers everywhere, unlike the standard library's distributions.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    double uniform(double lo = 0.0, double hi = 1.0) {
        return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
    }
    double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)) % (hi - lo + 1); }
    bool chance(double p) { return uniform() < p; }
    // One of the range's ends now and then, a value inside it otherwise.
    double unit() { return chance(0.2) ? (chance(0.5) ? 0.0 : 1.0) : uniform(); }
    glm::dvec3 colour() { return {unit(), unit(), unit()}; }

private:
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::uint64_t state_;
};

double attenuation_coefficient(Random& random) {
    if (random.chance(0.4)) return 0.0;
    if (random.chance(0.2)) return random.chance(0.5) ? 1e-6 : 1e6;
    return random.log_uniform(1e-6, 1e6);
}

SceneLight random_light(Random& random) {
    SceneLight light;
    light.ambient = random.colour() * 0.3;
    light.diffuse = random.colour();
    light.specular = random.colour();
    light.orbit =
        Orbit{random.log_uniform(1.0, 1000.0), random.uniform(-180.0, 180.0), random.uniform(-90.0, 90.0)};
    if (random.chance(0.6)) {
        light.attenuation = {attenuation_coefficient(random), attenuation_coefficient(random),
                             attenuation_coefficient(random)};
        if (light.attenuation == Attenuation{0.0, 0.0, 0.0}) light.attenuation.constant = 1.0;
    }
    return light;
}

double shininess(Random& random, LightingModel model) {
    double top = model == LightingModel::fixed_function ? kMaxFixedFunctionShininess : 10000.0;
    if (random.chance(0.3)) {
        const double ends[] = {0.0, 1.0, 1e-6, top};
        return ends[random.integer(0, 3)];
    }
    return random.log_uniform(1.0, top);
}

// The eye on an orbit around the target, at the closest distance scrolling allows plus a gap from
// nothing to far away; a fifth of them look from within 10° of a pole, above or below.
Camera random_camera(Random& random, const Scene& scene, double aspect) {
    Camera lens = scene.camera;
    double pick = random.uniform();
    lens.fovy_deg = pick < 0.3 ? random.log_uniform(1.0, 20.0)
                               : (pick < 0.8 ? random.uniform(20.0, 90.0) : random.uniform(90.0, 150.0));
    lens.near = random.log_uniform(1e-3, 0.5);
    lens.target = random.chance(0.7)
                      ? glm::dvec3(0.0)
                      : glm::dvec3(random.uniform(-2, 2), random.uniform(-4, 4), random.uniform(-2, 2));
    double phi = random.chance(0.2) ? (random.chance(0.5) ? 1.0 : -1.0) * random.uniform(80.0, 90.0)
                                    : random.uniform(-80.0, 80.0);
    Orbit orbit{1.0, random.uniform(-180.0, 180.0), phi};
    glm::dvec3 direction = glm::normalize(orbit_offset(orbit));
    Scene probe = scene;
    probe.camera = lens;
    double closest = closest_camera_distance(probe, lens.target, direction, aspect);
    double gap = random.chance(0.3) ? random.log_uniform(1e-3, 0.3) : random.log_uniform(0.3, 300.0);
    orbit.radius = std::max(closest, 1e-3) + gap;
    lens.far = orbit.radius + 20.0 +
               (random.chance(0.1) ? -random.uniform(0.0, 15.0) : random.log_uniform(1.0, 1e4));
    Camera camera = orbit_camera(lens, orbit);
    probe.camera = camera;
    // Above what the depth buffer can hold (the validator refuses less), with room for its rounding.
    camera.near = std::max(camera.near, 1.02 * lowest_near_plane(probe));
    camera.far = std::max(camera.far, 2.0 * camera.near);
    return camera;
}

std::size_t covered_pixels(const Image& image) {
    std::size_t covered = 0;
    for (std::size_t k = 3; k < image.rgba.size(); k += 4) covered += image.rgba[k] > 0;
    return covered;
}

}  // namespace

SweepCase sweep_case(std::uint64_t seed, int index, int max_side) {
    Random random(seed * 0x2545f4914f6cdd1dULL + static_cast<std::uint64_t>(index));
    SweepCase c;
    max_side = std::max(max_side, 64);
    c.width = static_cast<int>(random.log_uniform(64.0, max_side + 1.0));
    c.height = random.chance(0.5) ? c.width : static_cast<int>(random.log_uniform(64.0, max_side + 1.0));
    Scene& scene = c.scene;
    scene = default_scene();
    scene.overlays.light_markers = false;
    scene.overlays.normals = false;
    scene.background = random.chance(0.5) ? glm::dvec3(0.0) : random.colour();
    if (random.chance(0.1)) {
        scene.object.shape = Shape::sphere;
        scene.object.radius = random.log_uniform(0.05, 20.0);
        scene.object.slices = random.integer(3, 64);
        scene.object.stacks = random.integer(2, 64);
    }
    scene.object.normals = random.chance(0.8) ? NormalMode::fixed : NormalMode::raw;
    scene.lighting.model.model = random.chance(0.5) ? LightingModel::phong : LightingModel::fixed_function;
    scene.lighting.model.attenuation_distance =
        random.chance(0.8) ? AttenuationDistance::light : AttenuationDistance::viewer;
    scene.lighting.model.global_ambient = random.colour() * 0.5;
    scene.lighting.shading = random.chance(0.5) ? ShadingRate::fragment : ShadingRate::vertex;
    scene.material = {random.colour(), random.colour(), random.colour(),
                      shininess(random, scene.lighting.model.model)};
    scene.lights.clear();
    int lights = random.integer(0, kMaxLights);
    for (int k = 0; k < lights; ++k) scene.lights.push_back(random_light(random));
    scene.camera = random_camera(random, scene, static_cast<double>(c.width) / c.height);
    // From a stream of its own, so that every other parameter of a case is what it was before
    // samples per pixel were swept.
    Random multisample(~(seed * 0x2545f4914f6cdd1dULL + static_cast<std::uint64_t>(index)));
    scene.samples = multisample.chance(0.5) ? 4 : 1;
    // Likewise the surface rate: half the cases that shade per fragment shade on the surface instead.
    Random surface(~(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(index)));
    if (scene.lighting.shading == ShadingRate::fragment && surface.chance(0.5))
        scene.lighting.shading = ShadingRate::surface;
    return c;
}

SweepResult check_case(const SweepCase& c, const GpuRender& gpu, const SweepContext& context) {
    SweepResult result;
    const Scene& scene = c.scene;
    result.egg = scene.object.shape == Shape::egg;
    if (result.egg) {
        TessellationEstimate estimate = estimate_tessellation(scene, c.width, c.height);
        result.n = estimate.n;
        result.target_predicted = estimate.target_met;
    }
    auto gpu_against_reference = [&](const Scene& drawn, Image& image) {
        image = gpu(drawn, c.width, c.height);
        ReferenceRender reference = context.level == MatchLevel::conformant
                                        ? render_reference(drawn, c.width, c.height, Conformance{context.subpixel_bits})
                                        : render_reference(drawn, c.width, c.height);
        Comparison comparison = compare_images(image, resolve_ties(image, reference.image, reference.alternatives).image);
        add_line_check(comparison, image, reference.lines);  // the conformant level's lines, judged as lines
        return comparison;
    };
    // The error target is against the point-sampled exact image: the 1-sample image is measured.
    Scene point_sampled = scene;
    point_sampled.samples = 1;
    Image image, multisampled;
    result.gpu_vs_reference = gpu_against_reference(point_sampled, image);
    result.multisample_skipped = scene.samples > 1 && !context.four_samples;
    if (scene.samples > 1 && context.four_samples)
        result.multisampled_vs_reference = gpu_against_reference(scene, multisampled);
    // The exact image: the egg's error target, the ray-cast's, and whether a sphere reaches any pixel.
    std::optional<Image> exact;
    if (result.egg || context.ray_cast || result.gpu_vs_reference.both_empty()) {
        exact = render_exact(point_sampled, c.width, c.height);
        result.exact_covered = covered_pixels(*exact);
    }
    std::optional<OutlineDistance> outline;
    if (result.egg || context.ray_cast) outline = exact_outline_distance(point_sampled, c.width, c.height);
    if (result.egg) {
        result.gpu_covered = covered_pixels(image);
        result.error = render_error(image, *exact, *outline);
        if (!result.multisample_skipped) result.band = check_outline_band(c, gpu);  // needs the samples
    }
    if (context.ray_cast)
        result.ray_cast_error = render_error(context.ray_cast(point_sampled, c.width, c.height), *exact, *outline);
    return result;
}

std::string describe_case(const SweepCase& c) {
    const Scene& s = c.scene;
    glm::dvec3 offset = s.camera.eye - s.camera.target;
    char text[256];
    std::snprintf(text, sizeof text, "%dx%d %s %s %s/%s %zu lights fovy %.1f gap %.3g elevation %.0f%s",
                  c.width, c.height, s.object.shape == Shape::egg ? "egg" : "sphere",
                  s.object.normals == NormalMode::fixed ? "fixed" : "raw",
                  s.lighting.model.model == LightingModel::phong ? "phong" : "fixed-function",
                  shading_rate_name(s.lighting.shading), s.lights.size(),
                  s.camera.fovy_deg, distance_to_object(s.object, s.camera.eye),
                  std::asin(std::clamp(offset.y / glm::length(offset), -1.0, 1.0)) * 180.0 / 3.14159265358979,
                  s.samples > 1 ? (", " + std::to_string(s.samples) + " samples").c_str() : "");
    return text;
}

}  // namespace phonglab
