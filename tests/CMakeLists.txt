include(Catch)

add_executable(phonglab_core_tests
  core/egg_test.cpp
  core/egg_mesh_test.cpp
  core/sphere_test.cpp
  core/lines_test.cpp
  core/orbit_test.cpp
  core/camera_test.cpp
  core/lighting_test.cpp
  core/scene_json_test.cpp
  core/atomic_file_test.cpp
  core/image_test.cpp
  core/rasterizer_test.cpp
  core/image_compare_test.cpp
  core/reference_renderer_test.cpp)
target_link_libraries(phonglab_core_tests PRIVATE phonglab_core Catch2::Catch2WithMain)
phonglab_target_defaults(phonglab_core_tests)
# The example scenes the scene tests load.
target_compile_definitions(phonglab_core_tests PRIVATE PHONGLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
catch_discover_tests(phonglab_core_tests TEST_PREFIX "core: " PROPERTIES LABELS core)

# [gpu]: rendered through OSMesa (llvmpipe) and checked against the CPU reference.
add_executable(phonglab_gpu_tests
  gpu/gpu_test_support.cpp
  gpu/gpu_matches_reference_test.cpp
  gpu/renderer_test.cpp)
target_link_libraries(phonglab_gpu_tests PRIVATE phonglab_headless glad Catch2::Catch2WithMain)
target_compile_definitions(phonglab_gpu_tests PRIVATE
  PHONGLAB_TEST_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/gpu-failures")
phonglab_target_defaults(phonglab_gpu_tests)
catch_discover_tests(phonglab_gpu_tests TEST_PREFIX "gpu: " PROPERTIES LABELS gpu)

# [controller]: the viewer's input handling, without a window.
add_executable(phonglab_app_tests app/controller_test.cpp)
target_link_libraries(phonglab_app_tests PRIVATE phonglab_controller Catch2::Catch2WithMain)
phonglab_target_defaults(phonglab_app_tests)
catch_discover_tests(phonglab_app_tests TEST_PREFIX "app: " PROPERTIES LABELS app)

# The real viewer under Xvfb, driven by xdotool (exit 77: a tool is missing, reported as skipped).
add_test(NAME "e2e: viewer under Xvfb" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer_e2e.sh $<TARGET_FILE:phonglab>)
set_tests_properties("e2e: viewer under Xvfb" PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 300)
