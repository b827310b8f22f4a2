// The pointer's events for handle_event (controller.h): the buttons start and end a drag of the
// selected light (left) or the camera (right), the cursor moves what is dragged, the wheel moves
// the camera nearer or farther.
#pragma once

#include <string>

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

void on_button(Update& u, const ButtonEvent& e);
void on_cursor(Update& u, const CursorEvent& e);
void on_scroll(Update& u, const ScrollEvent& e);

// The camera distance nearest `wanted` that the wheel allows: never into the object or so close
// that the near plane cuts it (a camera already closer is not pushed out), nor beyond
// kMaxCameraDistance; the panel's distance keeps to it too.
double allowed_camera_distance(const ViewerState& s, double wanted);

// "camera at theta 0.0 phi 0.0 distance 20.00": what a camera drag says where the button is released.
std::string camera_line(const ViewerState& s);

}  // namespace phonglab::app
