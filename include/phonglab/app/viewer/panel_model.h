// The viewer's panel as a list of values: every value of the scene, and the viewer's own settings
// that the keys change, in the scene file's names. The desktop draws it with Dear ImGui
// (imgui_panel.h), the page with its own controls; both hand a changed value back as a PanelEvent,
// which the controller applies and says as the key for it does.
#pragma once

#include <vector>

#include "phonglab/app/viewer/controller.h"
#include "phonglab/app/viewer/panel_value.h"

namespace phonglab::app {

// The values in the order the panel lists them, under their groups: the light selection, the
// selected light, the material, the object, the lighting, the image, the overlays, the camera.
// "auto" tessellation shows `drawn_tessellation`, the N the renderer drew, or where it has drawn
// none yet (0), the N it resolves to for the window (auto_tessellation.h).
std::vector<PanelValue> panel_values(const ViewerState& state, int drawn_tessellation = 0);

}  // namespace phonglab::app
