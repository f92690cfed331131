# The command line's output paths: every report and plot command run with folder names a shell would split or
# execute, by the build tree's and an installed `morgana` (label integration: it installs, and runs lavapipe).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: integration.cli_output_paths is not registered")
  return()
endif()
set(work ${CMAKE_BINARY_DIR}/test-out/cli_output_paths)
add_test(NAME integration.cli_output_paths.install
         COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${work}/prefix)
add_test(NAME integration.cli_output_paths
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/output_paths_test.py
                 --build-morgana $<TARGET_FILE:morgana_cli> --installed-morgana ${work}/prefix/${CMAKE_INSTALL_BINDIR}/morgana
                 --work-dir ${work})
set_tests_properties(integration.cli_output_paths.install PROPERTIES LABELS integration TIMEOUT 120
                     FIXTURES_SETUP cli_installed)
set_tests_properties(integration.cli_output_paths PROPERTIES LABELS integration TIMEOUT 300
                     FIXTURES_REQUIRED cli_installed)
# `morgana ocean height` against the scene's GPU field (lavapipe).
add_test(NAME cli.ocean_height
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ocean_height_test.py --morgana $<TARGET_FILE:morgana_cli>)
set_tests_properties(cli.ocean_height PROPERTIES LABELS gpu TIMEOUT 120)
# `morgana sky lighting`: its JSON keys (docs/integration.md §14) and its errors.
add_test(NAME integration.cli_sky_lighting
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sky_lighting_test.py $<TARGET_FILE:morgana_cli>)
set_tests_properties(integration.cli_sky_lighting PROPERTIES LABELS integration TIMEOUT 300)
