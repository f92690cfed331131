# The demo window (and its resize test). The GPU tests run it under a virtual X server
# (xvfb-run: CI has no display) with validation on; vk_layer_settings.txt here makes the layer also log to stdout,
# so messages while the device and instance are destroyed (leaked objects) fail the tests through the regex.
add_executable(morgana_unit_demo_controls controls_test.cpp scene_edit_test.cpp)
target_link_libraries(morgana_unit_demo_controls PRIVATE morgana_demo GTest::gtest GTest::gtest_main)
target_compile_options(morgana_unit_demo_controls PRIVATE ${MORGANA_WARNINGS})
add_test(NAME demo.controls COMMAND morgana_unit_demo_controls)  # one test: it carries both labels
set_tests_properties(demo.controls PROPERTIES LABELS "unit;demo")

add_test(NAME demo.no_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
         $<TARGET_FILE:morgana_cli> demo --frames 1)
set_tests_properties(demo.no_display PROPERTIES LABELS "unit;demo"
                     PASS_REGULAR_EXPRESSION "no display: .*use `morgana render --scene \\.\\.\\. --out file\\.png`")

# A --set the scene table refuses fails before any window opens, naming the key and its range.
add_test(NAME demo.set_refused COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
         $<TARGET_FILE:morgana_cli> demo --frames 1 --set sky.turbidity=11)
set_tests_properties(demo.set_refused PROPERTIES LABELS "unit;demo"
                     PASS_REGULAR_EXPRESSION "--set sky.turbidity=11: sky.turbidity: 11 is outside the allowed range \\[1, 10\\]")

# The window tests run through xvfb.sh: under xvfb-run, or skipped (exit 77) with a message where it is missing.
set(xvfb ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.sh)
add_executable(morgana_demo_png_check png_check.cpp)
target_link_libraries(morgana_demo_png_check PRIVATE morgana::morgana morgana_testkit morgana_image_io)
target_compile_options(morgana_demo_png_check PRIVATE ${MORGANA_WARNINGS})

set(out ${CMAKE_BINARY_DIR}/test-out/demo)
file(MAKE_DIRECTORY ${out})
set(demo_env "MORGANA_VALIDATION=1;VK_LAYER_SETTINGS_PATH=${CMAKE_CURRENT_SOURCE_DIR}")
set(validation_regex "Validation (Performance )?(Error|Warning)")
# demo.<name>: runs the demo at 320×180 with the panel shown and `demo_args`, writing <name>.png (the tone-mapped
# frame: screenshots leave the panel out); demo.<name>.check then checks it with `check_args`.
function(morgana_demo_test name check_args)
  add_test(NAME demo.${name}
           COMMAND ${xvfb} $<TARGET_FILE:morgana_cli> demo --scene default --width 320 --height 180
                   ${ARGN} --screenshot ${out}/${name}.png)
  # One X server at a time: `xvfb-run -a` picks a free display number but two starting together can pick the same.
  set_tests_properties(demo.${name} PROPERTIES LABELS "gpu;demo" TIMEOUT 120 FIXTURES_SETUP demo_${name}
                       RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 ENVIRONMENT "${demo_env}"
                       FAIL_REGULAR_EXPRESSION "${validation_regex}")
  add_test(NAME demo.${name}.check COMMAND ${xvfb} --no-server $<TARGET_FILE:morgana_demo_png_check>
                                           ${out}/${name}.png 320 180 ${check_args})
  set_tests_properties(demo.${name}.check PROPERTIES LABELS "gpu;demo" TIMEOUT 60 FIXTURES_REQUIRED demo_${name}
                       SKIP_RETURN_CODE 77 ENVIRONMENT "VK_LAYER_SETTINGS_PATH=${CMAKE_CURRENT_SOURCE_DIR}"
                       FAIL_REGULAR_EXPRESSION "${validation_regex}")
endfunction()

morgana_demo_test(screenshot "" --frames 10)
morgana_demo_test(resize "" --frames 10 --resize-test)
# The first frame against the offline render of the same scene (same simulated time): what the window shows is
# what the renderer drew. Its EXR capture (the frame's second view, linear radiance) against the offline HDR render.
morgana_demo_test(first_frame "--compare-scene;default;--exr;${out}/first_frame.exr" --frames 1 --exr ${out}/first_frame.exr)

# The panel is drawn over the frame in the window (the window screenshot differs from the tone-mapped one where the
# panel is: 0.89 of the pixels at 320x180 on lavapipe, the check asks for 0.3), and not at all when hidden.
morgana_demo_test(panel_shown "--differs-from;${out}/panel_shown_window.png;0.3" --frames 3
                  --window-screenshot ${out}/panel_shown_window.png)
morgana_demo_test(panel_hidden "--matches;${out}/panel_hidden_window.png" --frames 3 --hide-panel
                  --window-screenshot ${out}/panel_hidden_window.png)

# A panel change changes the picture: the same edits the widgets make, given as --set after 3 frames (manual
# exposure, so the meter does not undo the change). Turbidity 2 -> 8 in the default twilight (sun 0.45 deg below
# the horizon): the hazier sky scatters more light around the set sun, mostly blue; the mean colour rises by
# 1.51 on lavapipe (EV 15), the check asks for 1.3.
set(panel_edits --frames 8 --set-after 3 --set tonemap.auto_exposure=false --set tonemap.ev=15)
morgana_demo_test(panel_turbidity_2 "" ${panel_edits} --set sky.turbidity=2)
morgana_demo_test(panel_turbidity_8 "--brighter-than;${out}/panel_turbidity_2.png;1.3" ${panel_edits} --set sky.turbidity=8)
set_tests_properties(demo.panel_turbidity_8.check PROPERTIES FIXTURES_REQUIRED "demo_panel_turbidity_8;demo_panel_turbidity_2")
# A change the renderer refuses (no such profile) is shown in the panel and the demo goes on with the old scene.
morgana_demo_test(panel_refused "" --frames 4 --set-after 2 --set atmosphere.profile=no-such-profile)
set_tests_properties(demo.panel_refused PROPERTIES
                     PASS_REGULAR_EXPRESSION "panel: atmosphere.profile = \"no-such-profile\" refused: .*no-such-profile")
