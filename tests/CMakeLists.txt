# Catch2 3 where the distribution has it, else 2.13; tests include it only through catch_compat.h.
find_package(Catch2 3 QUIET)
if(NOT Catch2_FOUND)
  find_package(Catch2 2.13 REQUIRED)
endif()
message(STATUS "phonglab tests: Catch2 ${Catch2_VERSION}")
include(Catch)
add_library(phonglab_catch INTERFACE)
target_link_libraries(phonglab_catch INTERFACE Catch2::Catch2WithMain)
target_include_directories(phonglab_catch INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phonglab_catch INTERFACE PHONGLAB_CATCH2_MAJOR=${Catch2_VERSION_MAJOR})
# A ctest test whose filter matches no Catch test (a ';' in its name splits it) would pass silently.
set(PHONGLAB_NO_TEST_RAN "No tests ran|No test cases matched")

add_executable(phonglab_core_tests
  core/model/egg_test.cpp
  core/model/egg_mesh_test.cpp
  core/model/sphere_test.cpp
  core/model/lines_test.cpp
  core/model/orbit_test.cpp
  core/model/camera_test.cpp
  core/model/lighting_test.cpp
  core/model/lighting_terms_test.cpp
  core/model/surface_step_test.cpp
  core/model/ray_hit_test.cpp
  core/model/mesh_edges_test.cpp
  core/render/inspection_arrows_test.cpp
  core/render/pixel_inspection_test.cpp
  core/scene/scene_json_test.cpp
  core/scene/json_pretty_test.cpp
  core/scene/scene_check_test.cpp
  core/scene/json_document_test.cpp
  core/image/atomic_file_test.cpp
  core/image/image_test.cpp
  core/image/png_text_test.cpp
  core/image/heatmap_test.cpp
  core/image/match_level_test.cpp
  core/raster/scan_coverage_test.cpp
  core/raster/setup_triangle_test.cpp
  core/raster/depth_buffer_test.cpp
  core/raster/raster_clip_test.cpp
  core/raster/setup_line_test.cpp
  core/raster/diamond_exit_test.cpp
  core/raster/multisample_raster_test.cpp
  core/render/reference_multisample_test.cpp
  core/image/image_compare_test.cpp
  core/image/image_compare_ties_test.cpp
  core/image/line_record_test.cpp
  core/image/sparse_layer_test.cpp
  core/image/atomic_file_set_test.cpp
  core/render/conformant_reference_test.cpp
  core/render/reference_renderer_test.cpp
  core/render/surface_rate_test.cpp
  core/render/sparse_reference_test.cpp
  fuzz/scene_round_trip.cpp
  fuzz/scene_corpus_test.cpp
  fuzz/compare_inputs.cpp
  fuzz/compare_corpus_test.cpp
  core/render/exact_renderer_test.cpp
  core/render/exact_area_samples_test.cpp
  core/image/render_error_test.cpp
  core/render/auto_tessellation_test.cpp
  core/sweep/verification_sweep_test.cpp
  core/sweep/outline_band_check_test.cpp
  core/model/triangle_clusters_test.cpp
  core/scene/camera_clearance_test.cpp
  core/scene/scene_file_doc_test.cpp
  core/scene/scene_edit_test.cpp)
target_include_directories(phonglab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)  # test_files.h, glm_catch.h
# The scene wing's private headers (json_pretty.h, json_document.h, scene_check.h), which their own tests include.
target_include_directories(phonglab_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core/scene)
target_link_libraries(phonglab_core_tests PRIVATE phonglab_core nlohmann_json::nlohmann_json phonglab_catch)
phonglab_target_defaults(phonglab_core_tests)
# The example scenes the scene tests load, and the fuzzer's corpus they replay.
target_compile_definitions(phonglab_core_tests PRIVATE PHONGLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                                       PHONGLAB_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus"
                                                       PHONGLAB_COMPARE_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/compare-corpus"
                                                       PHONGLAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
                                                       PHONGLAB_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/regression")
catch_discover_tests(phonglab_core_tests TEST_PREFIX "core: "
                     PROPERTIES LABELS core FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")

# [gpu]: rendered through a headless context and checked against the CPU reference, once per context
# this build has (PHONGLAB_CONTEXT picks it): "gpu egl: ..." and "gpu osmesa: ...". A build with
# neither still builds them; each then exits 77 saying why, and ctest reports it as skipped. The gl
# library's own tests (tests/gl) and the headless contexts' (tests/headless) run in the same
# executable, on the same contexts.
add_executable(phonglab_gpu_tests
  gpu/gpu_test_support.cpp
  gpu/gpu_matches_reference_test.cpp
  gpu/no_lights_test.cpp
  gpu/auto_tessellation_gpu_test.cpp
  gpu/verification_sweep_gpu_test.cpp
  gpu/regression_scenes_test.cpp
  gpu/rasterizer_calibration_test.cpp
  gpu/normal_lines_views_test.cpp
  gpu/scene_space_test.cpp
  gpu/sample_pattern_test.cpp
  gpu/multisample_match_test.cpp
  gpu/conformant_level_test.cpp
  gpu/conformant_lines_test.cpp
  gpu/term_views_test.cpp
  gpu/ray_cast_test.cpp
  gl/renderer_test.cpp
  gl/multisample_test.cpp
  gl/text_overlay_test.cpp
  app/viewer/scale_bar_frame_test.cpp app/viewer/imgui_panel_frame_test.cpp
  app/viewer/viewer_session_frame_test.cpp)
target_include_directories(phonglab_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gpu)  # gpu_test_support.h
target_link_libraries(phonglab_gpu_tests PRIVATE phonglab_headless phonglab_viewer glad phonglab_catch)
target_compile_definitions(phonglab_gpu_tests PRIVATE
  PHONGLAB_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/regression"
  PHONGLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  PHONGLAB_TEST_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/gpu-failures")
phonglab_target_defaults(phonglab_gpu_tests)
set(gpu_contexts)
if(PHONGLAB_WITH_EGL)
  list(APPEND gpu_contexts egl)
endif()
if(PHONGLAB_WITH_OSMESA)
  list(APPEND gpu_contexts osmesa)
endif()
if(PHONGLAB_WITH_EGL AND PHONGLAB_WITH_OSMESA)
  # Both contexts draw each test scene: run once, in the EGL registration.
  target_sources(phonglab_gpu_tests PRIVATE headless/contexts_agree_test.cpp)
endif()
# Registers a GPU test executable once per headless context this build has (PREFIX "gpu" gives
# "gpu egl: …", "gpu osmesa: …"), with EGL_SPEC and OTHER_SPEC as Catch's test specs: Catch names
# its discovery files by the test spec alone, so two registrations must spell theirs differently.
# With no context, its tests are registered once and report themselves skipped (exit 77).
function(phonglab_discover_on_contexts target prefix egl_spec other_spec)
  foreach(context ${gpu_contexts})
    set(spec "${other_spec}")
    if(context STREQUAL "egl")
      set(spec "${egl_spec}")
    endif()
    string(REPLACE "CONTEXT" "${context}" spec "${spec}")
    catch_discover_tests(${target} TEST_PREFIX "${prefix} ${context}: " TEST_SPEC ${spec}
                         PROPERTIES LABELS gpu ENVIRONMENT "PHONGLAB_CONTEXT=${context}"
                                    FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}"
                                    SKIP_REGULAR_EXPRESSION "PHONGLAB-SKIPPED")
  endforeach()
  if(NOT gpu_contexts)
    catch_discover_tests(${target} TEST_PREFIX "${prefix}: "
                         PROPERTIES LABELS gpu SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")
  endif()
endfunction()

if(NOT gpu_contexts)
  message(STATUS "GPU tests: skipped (no headless context: PHONGLAB_WITH_EGL and PHONGLAB_WITH_OSMESA are OFF)")
endif()
# The contexts-agree test runs once, in the EGL registration.
phonglab_discover_on_contexts(phonglab_gpu_tests gpu "" "~[contexts]")

# A slice of the [gpu] suite and of `phonglab verify` on Mesa's second rasterizer, softpipe
# (GALLIUM_DRIVER=softpipe: 4 subpixel bits, 1 sample per pixel), held to the conformant level, so
# that every run shows the match holds off llvmpipe too.
if(PHONGLAB_WITH_EGL)
  add_test(NAME "gpu softpipe: the conformant level's tests" COMMAND phonglab_gpu_tests "[conformant]~[multisample]")
  add_test(NAME "gpu softpipe: verify, six views"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/softpipe_slice.sh $<TARGET_FILE:phonglab>)
  set_tests_properties("gpu softpipe: the conformant level's tests" "gpu softpipe: verify, six views"
                       PROPERTIES LABELS gpu SKIP_RETURN_CODE 77
                                  ENVIRONMENT "PHONGLAB_CONTEXT=egl;GALLIUM_DRIVER=softpipe")
endif()

# [gpu] too, beside the bench's comparison renderers they test: each draws what phonglab's renderer does.
add_executable(phonglab_bench_tests gpu/gpu_test_support.cpp app/cli/bench/comparison_renderer_test.cpp)
target_include_directories(phonglab_bench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gpu)
target_link_libraries(phonglab_bench_tests PRIVATE phonglab_bench phonglab_catch)
target_compile_definitions(phonglab_bench_tests PRIVATE
  PHONGLAB_TEST_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/bench-failures")
phonglab_target_defaults(phonglab_bench_tests)
# On each context, as the gpu tests: the comparison renderers draw in HeadlessRenderer's context
# (every test here is [gpu]; the OSMesa registration spells that selection another way).
phonglab_discover_on_contexts(phonglab_bench_tests bench "[gpu]" "[gpu],[CONTEXT]")

# The phonglab binary under bad input and faults, run as a user runs it (tests/app/cli/faults_test.sh).
# The third argument: the headless contexts this build has (none: the sections that render are skipped).
string(JOIN " " gpu_context_words ${gpu_contexts})
foreach(section bad-input command-line gl-faults saving no-lights depth-ties levels)
  add_test(NAME "cli: ${section}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/faults_test.sh $<TARGET_FILE:phonglab> ${section}
                   "${gpu_context_words}")
  set_tests_properties("cli: ${section}" PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
endforeach()

# phonglab inspect: bad input, and the terms summing to the colour for both models and shading rates.
foreach(section bad-input terms)
  add_test(NAME "cli: inspect ${section}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/inspect_test.sh $<TARGET_FILE:phonglab> ${section}
                   "${gpu_context_words}")
  set_tests_properties("cli: inspect ${section}" PROPERTIES LABELS cli)
endforeach()

# phonglab bench --quick writes its tables and CSVs under their names (not under the sanitizers: the
# bench is a release tool, and its study takes minutes there).
if(NOT PHONGLAB_SANITIZE)
  add_test(NAME "cli: bench --quick writes its tables and CSVs"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/bench_files_test.sh $<TARGET_FILE:phonglab>)
  set_tests_properties("cli: bench --quick writes its tables and CSVs" PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
endif()

add_test(NAME "cli: verify" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/verify_test.sh $<TARGET_FILE:phonglab>)
set_tests_properties("cli: verify" PROPERTIES LABELS cli)

# [controller]: the viewer's input handling, without a window.
add_executable(phonglab_app_tests app/viewer/controller_test.cpp app/viewer/light_drag_test.cpp app/viewer/help_layout_test.cpp
                                      app/viewer/scene_saving_test.cpp app/viewer/drag_frame_test.cpp app/viewer/inspect_keys_test.cpp
                                      app/viewer/coefficient_keys_test.cpp app/viewer/panel_model_test.cpp
                                      app/viewer/term_scale_bar_test.cpp)
target_link_libraries(phonglab_app_tests PRIVATE phonglab_controller phonglab_catch)
target_compile_definitions(phonglab_app_tests PRIVATE PHONGLAB_PANEL_VALUES="${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/panel_values.txt")
phonglab_target_defaults(phonglab_app_tests)
catch_discover_tests(phonglab_app_tests TEST_PREFIX "app: "
                     PROPERTIES LABELS app FAIL_REGULAR_EXPRESSION "${PHONGLAB_NO_TEST_RAN}")

# The real viewer under Xvfb, driven by xdotool (exit 77: a tool is missing, reported as skipped).
add_test(NAME "e2e: viewer under Xvfb" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/viewer_e2e.sh $<TARGET_FILE:phonglab>)
set_tests_properties("e2e: viewer under Xvfb" PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 600)

# A long viewer session: 10 000 X events under Xvfb, a stable footprint, colours on the 0.1 grid.
add_test(NAME "soak: 10000 viewer events under Xvfb"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/viewer_soak.sh $<TARGET_FILE:phonglab> 10000)
set_tests_properties("soak: 10000 viewer events under Xvfb" PROPERTIES LABELS soak SKIP_RETURN_CODE 77 TIMEOUT 600)

# Under the sanitizers: with the system libraries' leaks suppressed (tests/sanitizers/lsan-system.supp),
# a frame drawn through Mesa leaves no report, and a leak in phonglab's code is still reported alone.
if(PHONGLAB_SANITIZE)
  add_executable(phonglab_deliberate_leak sanitizers/deliberate_leak.cpp)
  target_link_libraries(phonglab_deliberate_leak PRIVATE phonglab_headless)
  phonglab_target_defaults(phonglab_deliberate_leak)
  add_test(NAME "gpu: a leak in phonglab's code is reported while Mesa's own are suppressed"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/leak_still_reported.sh
                   $<TARGET_FILE:phonglab_deliberate_leak>)
  set_tests_properties("gpu: a leak in phonglab's code is reported while Mesa's own are suppressed"
                       PROPERTIES LABELS gpu SKIP_RETURN_CODE 77)
endif()

# The house's rules on the source tree (docs/house.md): sizes, comment blocks, headers, arrows, rooms.
# "house: each rule finds a breach" runs them on a small tree made with one breach of each.
foreach(rule sizes comments headers arrows rooms self-test)
  add_test(NAME "house: ${rule}" COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/house/house_check.py
                                         ${PROJECT_SOURCE_DIR} ${rule})
  set_tests_properties("house: ${rule}" PROPERTIES LABELS house)
endforeach()
