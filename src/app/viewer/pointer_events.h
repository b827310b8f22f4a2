// The pointer's events for handle_event (controller.h): the buttons start and end a drag of the
// selected light (left) or the camera (right), the cursor moves what is dragged, the wheel moves
// the camera nearer or farther.
#pragma once

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

void on_button(Update& u, const ButtonEvent& e);
void on_cursor(Update& u, const CursorEvent& e);
void on_scroll(Update& u, const ScrollEvent& e);

}  // namespace phonglab::app
