// What a frame draws while a drag lasts. "auto" tessellation is estimated from the camera, the
// window and the lights (auto_tessellation.h), so every step of a camera or a light drag would
// estimate again and often rebuild the mesh. While a drag lasts the frames keep the N last drawn;
// once the mouse rests (kSettleSeconds without a motion, the button still held) or the button is
// released, the next frame estimates again, so the N a resting view shows always meets the target.
#pragma once

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

// How long the mouse rests in a drag before the frame estimates N again.
inline constexpr double kSettleSeconds = 0.2;

// The scene a frame draws: `state.scene`, except that during a drag (unless `settled`) an "auto"
// egg keeps `drawn_n`, the N the last frame drew (0: none drawn yet, so none kept).
Scene scene_to_draw(const ViewerState& state, int drawn_n, bool settled);

// True where scene_to_draw would keep an N: a drag of an auto egg, after a frame was drawn.
bool keeps_n(const ViewerState& state, int drawn_n);

}  // namespace phonglab::app
