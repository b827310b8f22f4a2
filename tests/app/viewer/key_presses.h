// Key presses for the controller's tests: a press, a held key's auto-repeat, a press with Shift, and
// the one console line a press should print.
#pragma once

#include <string>

#include "catch_compat.h"

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app::key_presses {

inline Update press(const ViewerState& s, Key key) {
    return handle_event(s, KeyEvent{key});
}
inline Update held(const ViewerState& s, Key key) {
    return handle_event(s, KeyEvent{key, /*repeat=*/true});
}
inline Update shifted(const ViewerState& s, Key key) {
    return handle_event(s, KeyEvent{key, /*repeat=*/false, /*shift=*/true});
}

inline ViewerState pressed(ViewerState s, Key key, int times = 1) {
    for (int i = 0; i < times; ++i) s = press(s, key).state;
    return s;
}

inline std::string only_line(const Update& u) {
    REQUIRE(u.lines.size() == 1);
    return u.lines[0];
}

}  // namespace phonglab::app::key_presses
