#include "phonglab/gl/frame_target.h"

#include <algorithm>
#include <cstddef>

#include <glm/vec3.hpp>

#include "gl/gl_api.h"

namespace phonglab::gl {

void begin_frame(const Scene& scene, int width, int height) {
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glm::vec3 background(scene.background);
    glClearColor(background.x, background.y, background.z, 0.0f);  // alpha 0: not covered
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void finish() {
    glFinish();
}

Image read_pixels(int width, int height) {
    Image image(width, height);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows run bottom to top, images' top to bottom: turned over in place, not through a copy
    // of the whole image (a gigabyte at the largest size render takes).
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
    return image;
}

}  // namespace phonglab::gl
