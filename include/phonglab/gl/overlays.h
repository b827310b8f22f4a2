// The normal lines and the light markers, drawn over the object. One of the pieces gl::Renderer
// draws its frame with, public so that the bench's comparison renderers are built from the same
// code; needs a current GL 3.3 core context in which GL is loaded (a gl::Renderer made in it).
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "phonglab/core/model/mesh.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/gpu_mesh.h"
#include "phonglab/gl/line_program.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

// The normal lines and the light markers, drawn over the object.
class Overlays {
public:
    Overlays();  // uploads the light marker
    // Rebuilds the normal lines of `mesh` where they are shown and the mesh or their length changed
    // since the last update; true when it uploaded.
    bool update(const Scene& scene, const Mesh& mesh, bool mesh_changed);
    // Over a width×height target; `style` the viewer's markers (renderer.h), plain by default.
    void draw(const LineProgram& lines, const Scene& scene, const FrameSetup& frame, int width, int height,
              const MarkerStyle& style = {}) const;

private:
    void draw_hidden_markers(const LineProgram& lines, const glm::dmat4& view_projection, const Scene& scene,
                             const FrameSetup& frame) const;
    void draw_marker(const LineProgram& lines, const glm::dmat4& model_view_projection, glm::dvec3 colour,
                     glm::dvec3 background, const MarkerStyle& style, glm::ivec2 size) const;
    void draw_ring(const LineProgram& lines, const glm::dmat4& view_projection, const FrameSetup& frame,
                   std::size_t selected, glm::ivec2 size) const;

    GpuMesh normal_lines_, marker_, ring_;
    double uploaded_normal_length_ = -1.0;  // -1: none uploaded, or stale
};

}  // namespace phonglab::gl
