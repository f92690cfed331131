# A libFuzzer target for the scene parser, run for a bounded time (MORGANA_FUZZ_SECONDS) in the reliability label.
find_program(MORGANA_CLANGXX NAMES clang++-14 clang++ REQUIRED)
set(MORGANA_FUZZ_SECONDS 60 CACHE STRING "How long the scene-parser fuzzer runs in the test suite")
add_test(NAME reliability.fuzz_scene_parser
  COMMAND ${CMAKE_COMMAND} -DCLANGXX=${MORGANA_CLANGXX} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DGENERATED_DIR=${CMAKE_BINARY_DIR}/generated/scene
          -DWORK_DIR=${CMAKE_BINARY_DIR}/test-out/fuzz -DSECONDS=${MORGANA_FUZZ_SECONDS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
set_tests_properties(reliability.fuzz_scene_parser PROPERTIES LABELS reliability TIMEOUT 600)
