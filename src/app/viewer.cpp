#include "viewer.h"

#include <iostream>

#include "commands.h"

namespace phonglab::app {

int viewer_command(const ViewerOptions& options) {
    RenderOptions render;
    render.scene_file = options.scene_file;
    std::cout << "phonglab: the window viewer is not built yet; rendering headlessly instead\n";
    return render_command(render);
}

}  // namespace phonglab::app
