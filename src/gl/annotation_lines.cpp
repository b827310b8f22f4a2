#include "phonglab/gl/annotation_lines.h"

#include "gl/gl_api.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/gl/gpu_mesh.h"
#include "phonglab/gl/line_program.h"

namespace phonglab::gl {

struct AnnotationLines::State {
    LineProgram program;
    std::vector<ColouredLines> uploaded;
    std::vector<std::unique_ptr<GpuMesh>> meshes;
};

AnnotationLines::AnnotationLines() : state_(std::make_unique<State>()) {}
AnnotationLines::~AnnotationLines() = default;

void AnnotationLines::draw(const std::vector<ColouredLines>& lines, const Scene& scene, int width, int height) {
    if (lines.empty()) return;
    if (state_->uploaded != lines) {
        state_->meshes.clear();
        for (const ColouredLines& group : lines) {
            state_->meshes.push_back(std::make_unique<GpuMesh>());
            state_->meshes.back()->upload_lines(group.points);
        }
        state_->uploaded = lines;
    }
    FrameSetup frame = frame_setup(scene, width, height);
    glm::dmat4 view_projection = frame.projection * frame.view;
    // A shift of dx pixels is clip x += dx · 2/width · w (as the viewer's markers are outlined).
    auto shifted = [&](int dx, int dy) {
        glm::dmat4 shift(1.0);
        shift[3][0] = 2.0 * dx / width;
        shift[3][1] = 2.0 * dy / height;
        return shift * view_projection;
    };
    glDisable(GL_DEPTH_TEST);
    // Two pixels wide (shifted by 0 and 1 pixel each way) inside a rim one pixel wider all round;
    // all the rims first, so that no rim cuts another arrow's line.
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t i = 0; i < lines.size(); ++i) {
            int low = pass == 0 ? -1 : 0, high = pass == 0 ? 2 : 1;
            for (int dy = low; dy <= high; ++dy)
                for (int dx = low; dx <= high; ++dx) {
                    state_->program.use(shifted(dx, dy), pass == 0 ? glm::dvec3(0.0) : lines[i].colour);
                    state_->meshes[i]->draw_lines();
                }
        }
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(0);
}

}  // namespace phonglab::gl
