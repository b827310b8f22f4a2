include(Catch)
# A ctest test whose filter matches no Catch test (a ';' in its name splits it) would pass silently.
set(PHONGLAB_NO_TEST_RAN "No tests ran|No test cases matched")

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
  core/image_compare_ties_test.cpp
  core/reference_renderer_test.cpp
  fuzz/scene_round_trip.cpp
  fuzz/scene_corpus_test.cpp
  core/exact_renderer_test.cpp
  core/render_error_test.cpp
  core/auto_tessellation_test.cpp
  core/triangle_clusters_test.cpp)
target_link_libraries(phonglab_core_tests PRIVATE phonglab_core Catch2::Catch2WithMain)
phonglab_target_defaults(phonglab_core_tests)
# The example scenes the scene tests load, and the fuzzer's corpus they replay.
target_compile_definitions(phonglab_core_tests PRIVATE PHONGLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                                       PHONGLAB_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
catch_discover_tests(phonglab_core_tests TEST_PREFIX "core: "
                     PROPERTIES LABELS core FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")

# [gpu]: rendered through OSMesa (llvmpipe) and checked against the CPU reference.
add_executable(phonglab_gpu_tests
  gpu/gpu_test_support.cpp
  gpu/gpu_matches_reference_test.cpp
  gpu/renderer_test.cpp
  gpu/no_lights_test.cpp
  gpu/auto_tessellation_gpu_test.cpp
  gpu/draw_options_test.cpp
  gpu/rasterizer_calibration_test.cpp
  gpu/normal_lines_views_test.cpp
  gpu/scene_space_test.cpp)
target_link_libraries(phonglab_gpu_tests PRIVATE phonglab_headless glad Catch2::Catch2WithMain)
target_compile_definitions(phonglab_gpu_tests PRIVATE
  PHONGLAB_TEST_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/gpu-failures")
phonglab_target_defaults(phonglab_gpu_tests)
catch_discover_tests(phonglab_gpu_tests TEST_PREFIX "gpu: "
                     PROPERTIES LABELS gpu FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")

# The phonglab binary under bad input and faults, run as a user runs it (tests/cli/faults_test.sh).
foreach(section bad-input gl-faults saving no-lights depth-ties)
  add_test(NAME "cli: ${section}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults_test.sh $<TARGET_FILE:phonglab> ${section})
  set_tests_properties("cli: ${section}" PROPERTIES LABELS cli)
endforeach()

# [controller]: the viewer's input handling, without a window.
add_executable(phonglab_app_tests app/controller_test.cpp)
target_link_libraries(phonglab_app_tests PRIVATE phonglab_controller Catch2::Catch2WithMain)
phonglab_target_defaults(phonglab_app_tests)
catch_discover_tests(phonglab_app_tests TEST_PREFIX "app: "
                     PROPERTIES LABELS app FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")

# The real viewer under Xvfb, driven by xdotool (exit 77: a tool is missing, reported as skipped).
add_test(NAME "e2e: viewer under Xvfb" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer_e2e.sh $<TARGET_FILE:phonglab>)
set_tests_properties("e2e: viewer under Xvfb" PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 300)

# A long viewer session: 10 000 X events under Xvfb, a stable footprint, colours on the 0.1 grid.
add_test(NAME "soak: 10000 viewer events under Xvfb"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/viewer_soak.sh $<TARGET_FILE:phonglab> 10000)
set_tests_properties("soak: 10000 viewer events under Xvfb" PROPERTIES LABELS soak SKIP_RETURN_CODE 77 TIMEOUT 600)
