// The interactive viewer (GLFW); where no display can be opened it renders headlessly instead.
#pragma once

#include <optional>
#include <string>

namespace phonglab::app {

struct ViewerOptions {
    std::optional<std::string> scene_file;
};

int viewer_command(const ViewerOptions& options);

}  // namespace phonglab::app
