# Builds the scene-parser fuzz target with clang (libFuzzer + ASan + UBSan) and runs it for a bounded time,
# seeded with the malformed-scene corpus. Called by ctest with -DCLANGXX= -DSOURCE_DIR= -DGENERATED_DIR= (the built-in
# scenes' generated include) -DWORK_DIR= -DSECONDS=
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus)
file(GLOB seeds ${SOURCE_DIR}/tests/data/corpus/scenes/*)
file(COPY ${seeds} DESTINATION ${WORK_DIR}/corpus)
execute_process(
  COMMAND ${CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -I${SOURCE_DIR}/engine/include -I${SOURCE_DIR}/modules/scene/include -I${SOURCE_DIR}/modules/ocean/include
          -I${GENERATED_DIR}
          ${SOURCE_DIR}/tests/fuzz/fuzz_scene.cpp ${SOURCE_DIR}/modules/scene/src/scene_json.cpp
          ${SOURCE_DIR}/modules/scene/src/sea_state.cpp ${SOURCE_DIR}/modules/ocean/src/spectrum.cpp
          ${SOURCE_DIR}/modules/ocean/src/short_waves.cpp
          ${SOURCE_DIR}/modules/scene/src/scene_schema.cpp ${SOURCE_DIR}/modules/scene/src/builtin_scenes.cpp
          ${SOURCE_DIR}/engine/src/json_lines.cpp
          ${SOURCE_DIR}/engine/src/error.cpp -o ${WORK_DIR}/fuzz_scene
  RESULT_VARIABLE built)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the fuzz target failed")
endif()
execute_process(
  COMMAND ${WORK_DIR}/fuzz_scene -max_total_time=${SECONDS} -max_len=4096 -print_final_stats=1 ${WORK_DIR}/corpus
  RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "the scene parser fuzzer found a crash (exit ${ran}); the input is in ${WORK_DIR}")
endif()
