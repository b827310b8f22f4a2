# The viewer as a web page (docs/web.md): index.html with the WebAssembly and its JavaScript inside
# (-sSINGLE_FILE=1, so that it also opens from a file), and scenes/ beside it for ?scene=.
add_executable(phonglab_web web_main.cpp web_viewer.cpp reference_check.cpp)
target_link_libraries(phonglab_web PRIVATE phonglab_viewer nlohmann_json::nlohmann_json)
set_target_properties(phonglab_web PROPERTIES OUTPUT_NAME index SUFFIX ".html"
                                              LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shell.html;${CMAKE_CURRENT_SOURCE_DIR}/page.js;${CMAKE_CURRENT_SOURCE_DIR}/glfw_key_name.js")
target_link_options(phonglab_web PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1
  -sMINIFY_HTML=0  # Debian has no htmlmin; the page stays readable
  -sEXPORTED_FUNCTIONS=_main,_malloc,_free -sEXPORTED_RUNTIME_METHODS=ccall,FS,UTF8ToString
  --shell-file ${CMAKE_CURRENT_SOURCE_DIR}/shell.html --pre-js ${CMAKE_CURRENT_SOURCE_DIR}/page.js
  --js-library ${CMAKE_CURRENT_SOURCE_DIR}/glfw_key_name.js)
phonglab_target_defaults(phonglab_web)

add_custom_command(TARGET phonglab_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/scenes
  COMMENT "Copying scenes/ beside the page"
  VERBATIM)
