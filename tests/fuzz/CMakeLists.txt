# The scene loader's libFuzzer target (PHONGLAB_FUZZ, clang only): scripts/fuzz.sh runs it.
add_executable(phonglab_scene_fuzzer scene_fuzzer.cpp scene_round_trip.cpp)
target_link_libraries(phonglab_scene_fuzzer PRIVATE phonglab_core)
target_link_options(phonglab_scene_fuzzer PRIVATE -fsanitize=fuzzer)
phonglab_target_defaults(phonglab_scene_fuzzer)
