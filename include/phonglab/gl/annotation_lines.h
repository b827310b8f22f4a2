// Lines drawn over a finished frame and never hidden by it (the inspector's arrows): each two pixels
// wide in its colour inside a one-pixel black rim, so that it reads over the lit object and over
// the background alike. Needs the current GL 3.3 core context a gl::Renderer was made in.
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/scene/scene.h"

namespace phonglab::gl {

struct ColouredLines {
    std::vector<glm::vec3> points;  // world space, two per line
    glm::dvec3 colour{1.0};

    bool operator==(const ColouredLines&) const = default;
};

class AnnotationLines {
public:
    AnnotationLines();
    ~AnnotationLines();
    AnnotationLines(const AnnotationLines&) = delete;
    AnnotationLines& operator=(const AnnotationLines&) = delete;

    // Over the bound width×height framebuffer, seen through the scene's camera; uploads only when
    // `lines` changed since the last call. Leaves the depth test as it found it (on).
    void draw(const std::vector<ColouredLines>& lines, const Scene& scene, int width, int height);

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace phonglab::gl
