#include "gl/gl_loading.h"

#include <string>

#include "gl/gl_api.h"

namespace phonglab::gl {

void load_gl(GlLoader loader) {
#if PHONGLAB_GLES
    (void)loader;  // emscripten links the OpenGL ES entry points: nothing to load
    const char* offered = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (!offered || std::string(offered).rfind("OpenGL ES 3", 0) != 0)
        throw GlError(std::string("OpenGL ES 3.0 (WebGL 2) is required; this context offers ") +
                      (offered ? offered : "an unknown version"));
#else
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0) throw GlError("cannot load OpenGL: the context offers no usable GL entry points");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        const char* offered = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        throw GlError(std::string("OpenGL 3.3 core is required; this context offers ") +
                      (offered ? offered : "an unknown version"));
    }
#endif
}

}  // namespace phonglab::gl
