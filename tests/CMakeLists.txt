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
  core/reference_renderer_test.cpp
  core/exact_renderer_test.cpp
  core/render_error_test.cpp
  core/auto_tessellation_test.cpp)
target_link_libraries(phonglab_core_tests PRIVATE phonglab_core Catch2::Catch2WithMain)
phonglab_target_defaults(phonglab_core_tests)
# The example scenes the scene tests load.
target_compile_definitions(phonglab_core_tests PRIVATE PHONGLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
catch_discover_tests(phonglab_core_tests TEST_PREFIX "core: " PROPERTIES LABELS core)

# [gpu]: rendered through OSMesa (llvmpipe) and checked against the CPU reference.
add_executable(phonglab_gpu_tests
  gpu/gpu_test_support.cpp
  gpu/gpu_matches_reference_test.cpp
  gpu/renderer_test.cpp
  gpu/auto_tessellation_gpu_test.cpp)
target_link_libraries(phonglab_gpu_tests PRIVATE phonglab_headless glad Catch2::Catch2WithMain)
target_compile_definitions(phonglab_gpu_tests PRIVATE
  PHONGLAB_TEST_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/gpu-failures")
phonglab_target_defaults(phonglab_gpu_tests)
catch_discover_tests(phonglab_gpu_tests TEST_PREFIX "gpu: " PROPERTIES LABELS gpu)
