// The controller's side of the panel (panel_model.h): a changed value applied to the state.
#pragma once

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

// Sets the value the event carries, made what the scene file allows, selects what the keys would
// then change (the light, the colour component or the coefficient) and says the line the key for
// it says; a value it does not know, or a light that is gone, says so and changes nothing.
void on_panel(Update& u, const PanelEvent& event);

}  // namespace phonglab::app
