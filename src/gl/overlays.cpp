#include "phonglab/gl/overlays.h"

#include <cmath>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/constants.hpp>

#include "gl/gl_api.h"
#include "phonglab/core/model/lines.h"

namespace phonglab::gl {
namespace {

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

}  // namespace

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

}  // namespace phonglab::gl
