// The auto tessellation's view of the scene (auto_tessellation.cpp, outline_predictor.cpp,
// shading_predictor.cpp): eye space and window coordinates, as frame_setup() gives them.
#pragma once

#include <algorithm>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::tessellation {

inline constexpr double kPi = std::numbers::pi;

// What a view needs to turn an eye-space point into window coordinates (pixels, y up).
struct View {
    glm::dmat4 view;
    glm::dmat4 projection;
    double near, far;
    int width, height;

    View(const Scene& scene, int w, int h)
        : near(scene.camera.near), far(scene.camera.far), width(w), height(h) {
        FrameSetup frame = frame_setup(scene, w, h);
        view = frame.view;
        projection = frame.projection;
    }

    glm::dvec3 eye_space(glm::dvec3 world) const { return glm::dvec3(view * glm::dvec4(world, 1.0)); }
    bool in_depth(glm::dvec3 eye) const { return -eye.z > near && -eye.z < far; }

    glm::dvec2 window(glm::dvec3 eye) const {
        glm::dvec4 clip = projection * glm::dvec4(eye, 1.0);
        return {(clip.x / clip.w + 1.0) * 0.5 * width, (clip.y / clip.w + 1.0) * 0.5 * height};
    }

    // How far, in pixels, the segment a–b stays from the image rectangle: 0 when it crosses it.
    double outside(glm::dvec2 a, glm::dvec2 b) const {
        if (crosses(a, b)) return 0.0;
        auto to_box = [&](glm::dvec2 p) {
            return glm::length(
                glm::dvec2(std::max({0.0, -p.x, p.x - width}), std::max({0.0, -p.y, p.y - height})));
        };
        auto to_segment = [&](glm::dvec2 p) {
            glm::dvec2 ab = b - a;
            double along =
                glm::dot(ab, ab) > 0.0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
            return glm::length(a + along * ab - p);
        };
        double distance = std::min(to_box(a), to_box(b));
        for (glm::dvec2 corner :
             {glm::dvec2(0, 0), glm::dvec2(width, 0), glm::dvec2(0, height), glm::dvec2(width, height)})
            distance = std::min(distance, to_segment(corner));
        return distance;
    }

private:
    bool crosses(glm::dvec2 a, glm::dvec2 b) const {  // Liang–Barsky against [0, w] × [0, h]
        double lo = 0.0, hi = 1.0;
        glm::dvec2 d = b - a;
        const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x, width - a.x, a.y, height - a.y};
        for (int k = 0; k < 4; ++k) {
            if (p[k] == 0.0) {
                if (q[k] < 0.0) return false;
            } else if (double r = q[k] / p[k]; p[k] < 0.0) {
                lo = std::max(lo, r);
            } else {
                hi = std::min(hi, r);
            }
        }
        return lo <= hi;
    }
};

}  // namespace phonglab::tessellation
