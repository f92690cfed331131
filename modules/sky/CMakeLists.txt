# The Hosek-Wilkie tables travel inside the library: the committed data file becomes a generated source at build
# time (no file lookup at run time, no network at build time).
set(sky_data ${CMAKE_CURRENT_SOURCE_DIR}/data/hosek_wilkie.bin)
set(sky_data_source ${CMAKE_CURRENT_BINARY_DIR}/generated/hosek_wilkie_data.cpp)
add_custom_command(
  OUTPUT ${sky_data_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${sky_data} -DOUTPUT=${sky_data_source} -DSYMBOL=morgana_sky_hosek_wilkie_data
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_binary.cmake
  DEPENDS ${sky_data} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_binary.cmake
  COMMENT "embed hosek_wilkie.bin"
  VERBATIM)

morgana_add_module(sky
  SOURCES
    src/dataset.cpp
    src/cook.cpp
    src/radiance.cpp
    src/solar.cpp
    src/colour.cpp
    src/twilight.cpp
    src/sky_texture.cpp
    src/sky_texture_pass.cpp
    src/sky_texture_cache.cpp
    src/sky_sample_error.cpp
    src/sky_sh9.cpp
    src/aerial_perspective.cpp
    ${sky_data_source}
  SHADERS
    ${PROJECT_SOURCE_DIR}/shaders/sky/sky_texture.comp)
