set(sun_shaders ${PROJECT_SOURCE_DIR}/shaders/sun)
morgana_add_module(sun
  SOURCES
    src/solar_position.cpp src/sun_bands.cpp src/sun_extent.cpp src/sun_reference.cpp src/sun_directional_light.cpp
    src/sky_dome.cpp src/view_extent.cpp src/sun_pass.cpp src/green_flash.cpp
  SHADERS
    ${PROJECT_SOURCE_DIR}/shaders/common/fullscreen.vert ${sun_shaders}/sun_sky.frag
    ${sun_shaders}/sun_sky_dome.vert ${sun_shaders}/sun_sky_dome.frag ${sun_shaders}/sun_disc.vert ${sun_shaders}/sun_disc.frag
  DEPENDS morgana_atmosphere morgana_sky)
