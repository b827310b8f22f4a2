# core <- gl <- app (and headless beside app). Each library lists its files; no globbing.

add_library(phonglab_core STATIC
  core/egg.cpp
  core/egg_mesh.cpp
  core/sphere.cpp
  core/lines.cpp
  core/orbit.cpp
  core/camera.cpp
  core/frame.cpp
  core/lighting.cpp
  core/scene.cpp
  core/scene_json.cpp
  core/scene_check.cpp
  core/json_document.cpp
  core/atomic_file.cpp
  core/image.cpp
  core/stb_impl.cpp)
target_include_directories(phonglab_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(phonglab_core SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
phonglab_target_defaults(phonglab_core)
