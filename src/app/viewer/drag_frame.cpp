#include "phonglab/app/viewer/drag_frame.h"

namespace phonglab::app {

bool keeps_n(const ViewerState& state, int drawn_n) {
    const ObjectSettings& object = state.scene.object;
    return state.drag != Drag::none && object.shape == Shape::egg &&
           object.tessellation == kAutoTessellation && drawn_n > 0;
}

Scene scene_to_draw(const ViewerState& state, int drawn_n, bool settled) {
    Scene scene = state.scene;
    if (keeps_n(state, drawn_n) && !settled) scene.object.tessellation = drawn_n;
    return scene;
}

}  // namespace phonglab::app
