# The libFuzzer targets (PHONGLAB_FUZZ, clang only), the scene loader's and compare's readers: scripts/fuzz.sh runs them.
add_executable(phonglab_scene_fuzzer scene_fuzzer.cpp scene_round_trip.cpp)
target_link_libraries(phonglab_scene_fuzzer PRIVATE phonglab_core)
target_link_options(phonglab_scene_fuzzer PRIVATE -fsanitize=fuzzer)
phonglab_target_defaults(phonglab_scene_fuzzer)

# compare's readers (the image, its records, the ties file and its line record): scripts/fuzz.sh runs it too.
add_executable(phonglab_compare_fuzzer compare_fuzzer.cpp compare_inputs.cpp)
target_link_libraries(phonglab_compare_fuzzer PRIVATE phonglab_core)
target_link_options(phonglab_compare_fuzzer PRIVATE -fsanitize=fuzzer)
phonglab_target_defaults(phonglab_compare_fuzzer)
