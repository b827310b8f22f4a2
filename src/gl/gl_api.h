// The OpenGL the gl library is written against: glad's OpenGL 3.3 core on the desktop, and in the
// web build (emscripten, docs/web.md) OpenGL ES 3.0, which is WebGL 2. The few things ES 3.0 lacks
// are guarded by PHONGLAB_GLES where they are used.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#define PHONGLAB_GLES 1
// WebGL 2 answers glGetInternalformativ's GL_SAMPLES but not GL_NUM_SAMPLE_COUNTS: the counts are
// found by asking for each, as on a GL 3.3 without the extension.
#define PHONGLAB_HAS_INTERNALFORMAT_QUERY 0
// WEBGL_multi_draw's call (emscripten's webgl/webgl1_ext.h declares it beside WebGL 1's API).
extern "C" void glMultiDrawElementsWEBGL(GLenum mode, const GLsizei* counts, GLenum type,
                                         const GLvoid* const* offsets, GLsizei drawcount);
#else
#include <glad/gl.h>
#define PHONGLAB_GLES 0
#define PHONGLAB_HAS_INTERNALFORMAT_QUERY GLAD_GL_ARB_internalformat_query
#endif
