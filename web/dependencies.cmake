# The web build's libraries (docs/web.md). glm, nlohmann-json and stb are header-only: taken from the
# host, one folder each, never /usr/include itself (its C headers are the host's, not emscripten's).
# GLFW and OpenGL ES 3.0 come with emscripten (-sUSE_GLFW=3, <GLES3/gl3.h>); no glad, no CLI11.
set(PHONGLAB_HOST_INCLUDE /usr/include CACHE PATH "Where the host's glm/, nlohmann/ and stb/ headers are")
set(HOST_HEADERS ${CMAKE_BINARY_DIR}/host_headers)
file(MAKE_DIRECTORY ${HOST_HEADERS})
foreach(library glm nlohmann stb)
  if(NOT EXISTS ${PHONGLAB_HOST_INCLUDE}/${library})
    message(FATAL_ERROR "the web build needs ${PHONGLAB_HOST_INCLUDE}/${library}: install it (scripts/setup.sh) "
                        "or point PHONGLAB_HOST_INCLUDE at its folder")
  endif()
  file(CREATE_LINK ${PHONGLAB_HOST_INCLUDE}/${library} ${HOST_HEADERS}/${library} SYMBOLIC)
endforeach()
foreach(target glm::glm nlohmann_json::nlohmann_json)
  add_library(${target} INTERFACE IMPORTED)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${HOST_HEADERS})
endforeach()
set(STB_INCLUDE_DIR ${HOST_HEADERS}/stb)
