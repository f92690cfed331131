find_package(nlohmann_json CONFIG REQUIRED)
morgana_add_module(scene
  SOURCES src/scene_schema.cpp src/scene_format.cpp src/scene_json.cpp src/builtin_scenes.cpp src/renderer.cpp src/frame_graph.cpp
    src/scene_waves.cpp src/sea_state.cpp src/frame_lighting.cpp src/quality.cpp
  DEPENDS morgana_atmosphere morgana_sky morgana_sun morgana_ocean morgana_tonemap)
# Header-only and used by the sources alone: the installed package does not require it (MorganaInstall.cmake).
target_link_libraries(morgana_scene PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
