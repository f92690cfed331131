find_package(GTest REQUIRED)
include(GoogleTest)

# tests/unit/<name>/*.cpp -> morgana_unit_<name> (CPU only, label "unit").
# tests/gpu/<name>/*.cpp  -> morgana_gpu_<name>  (lavapipe + validation layer, label "gpu").
# tests/reliability/<name>/*.cpp -> morgana_reliability_<name> (label "reliability").
# Each links morgana::<name> when that module exists, else the engine.
function(morgana_test_dirs kind label)
  file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(dir IN LISTS dirs)
    if(NOT IS_DIRECTORY ${dir})
      continue()
    endif()
    get_filename_component(name ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(NOT sources)
      continue()
    endif()
    set(exe morgana_${kind}_${name})
    add_executable(${exe} ${sources})
    if(TARGET morgana_${name})
      target_link_libraries(${exe} PRIVATE morgana_${name})
    endif()
    target_link_libraries(${exe} PRIVATE morgana_test_support GTest::gtest GTest::gtest_main)
    target_compile_options(${exe} PRIVATE ${MORGANA_WARNINGS})
    gtest_discover_tests(${exe} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
    add_dependencies(morgana_${label}_tests ${exe})
  endforeach()
endfunction()

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(morgana_test_support STATIC ${support_sources})
target_include_directories(morgana_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(morgana_test_support PRIVATE
  MORGANA_GOLDEN_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  MORGANA_TEST_OUT_DEFAULT="${CMAKE_BINARY_DIR}/test-out"
  MORGANA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(morgana_test_support PUBLIC morgana::morgana morgana_testkit morgana_image_io GTest::gtest)

# morgana_<label>_tests builds one kind alone (the sanitizer run builds only the unit tests: tools/test.sh).
foreach(label unit gpu reliability)
  add_custom_target(morgana_${label}_tests)
endforeach()
morgana_test_dirs(unit unit)
morgana_test_dirs(gpu gpu)
# The long soak (10 000 frames in flight with random scene changes): `ctest -L soak`, outside the default run.
add_test(NAME morgana_gpu_frames_soak COMMAND morgana_gpu_frames --gtest_filter=FramesInFlight.SoakWithRandomSceneChanges)
set_tests_properties(morgana_gpu_frames_soak PROPERTIES LABELS soak ENVIRONMENT MORGANA_SOAK_FRAMES=10000)
# The coverage sweep at its full size (504 cameras x 2 presets, ~8 min on 2 cores): `ctest -L slow`.
add_test(NAME morgana_gpu_scene_coverage_full COMMAND morgana_gpu_scene --gtest_filter=ViewCoverage.*)
set_tests_properties(morgana_gpu_scene_coverage_full PROPERTIES LABELS slow ENVIRONMENT MORGANA_COVERAGE_CAMERAS=504)
morgana_test_dirs(reliability reliability)  # extreme sweeps and malformed input (run alone: ctest -L reliability)
add_subdirectory(fuzz)
add_subdirectory(consumer)  # installed-package test (label integration)
if(TARGET morgana_cli)  # the demo window and command line tests need the CLI
  add_subdirectory(demo)
  add_subdirectory(cli)
endif()
