find_package(nlohmann_json CONFIG REQUIRED)
morgana_add_module(scene
  SOURCES src/scene_schema.cpp src/scene_format.cpp src/scene_json.cpp src/builtin_scenes.cpp src/renderer.cpp src/frame_graph.cpp
    src/scene_waves.cpp src/sea_state.cpp src/frame_lighting.cpp src/quality.cpp
  DEPENDS morgana_atmosphere morgana_sky morgana_sun morgana_ocean morgana_tonemap)
# Header-only and used by the sources alone: the installed package does not require it (MorganaInstall.cmake).
target_link_libraries(morgana_scene PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The built-in scenes are the JSON files in scenes/ (a user's starting points), embedded as raw strings: the
# generated builtin_scenes.inc, remade when a file changes (CMake re-runs).
file(GLOB builtin_scene_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)
set(builtin_scene_entries "")
foreach(file IN LISTS builtin_scene_files)
  get_filename_component(scene_name ${file} NAME_WE)
  file(READ ${file} scene_text)
  string(APPEND builtin_scene_entries "{\"${scene_name}\", R\"json(${scene_text})json\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${builtin_scene_files})
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/scene/builtin_scenes.inc CONTENT "@builtin_scene_entries@" @ONLY)
target_include_directories(morgana_scene PRIVATE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated/scene>)
