#include "phonglab/gl/grey_ramp.h"

#include "gl_api.h"

namespace phonglab::gl {
namespace {

// GL's scissor box counts rows from the bottom; `top` counts them from the top.
void clear_box(int x, int top, int width, int height, int framebuffer_height, float grey) {
    glScissor(x, framebuffer_height - top - height, width, height);
    glClearColor(grey, grey, grey, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

void draw_grey_ramp(glm::ivec2 origin, int levels, int column_width, int height, int framebuffer_height) {
    GLboolean scissored = glIsEnabled(GL_SCISSOR_TEST);
    GLfloat clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glEnable(GL_SCISSOR_TEST);
    clear_box(origin.x - 1, origin.y - 1, levels * column_width + 2, height + 2, framebuffer_height, 1.0f);
    for (int i = 0; i < levels; ++i)
        clear_box(origin.x + i * column_width, origin.y, column_width, height, framebuffer_height,
                  static_cast<float>(i) / static_cast<float>(levels - 1));
    if (!scissored) glDisable(GL_SCISSOR_TEST);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
}

}  // namespace phonglab::gl
