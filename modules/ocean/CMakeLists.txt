set(ocean_shaders ${PROJECT_SOURCE_DIR}/shaders/ocean)
morgana_add_module(ocean
  SOURCES
    src/spectrum.cpp src/short_waves.cpp src/cascade.cpp src/whitecaps.cpp         # the wave model
    src/gpu_fft.cpp src/gpu_fft_passes.cpp src/ocean_waves.cpp                     # the wave field on the GPU
    src/surface_light.cpp src/surface_grid.cpp src/surface_uniforms.cpp src/surface_texels.cpp
    src/ocean_surface_pass.cpp                                                     # the sea drawn
    src/surface_query.cpp                                                          # heights for the host
  SHADERS
    ${ocean_shaders}/ocean_spectrum.comp ${ocean_shaders}/ocean_fft_r8.comp ${ocean_shaders}/ocean_fft_r16.comp
    ${ocean_shaders}/ocean_surface.vert ${ocean_shaders}/ocean_surface.frag
    ${ocean_shaders}/ocean_surface_gouraud.vert ${ocean_shaders}/ocean_surface_gouraud.frag
    ${ocean_shaders}/ocean_grid_lighting.comp
    ${PROJECT_SOURCE_DIR}/shaders/common/fullscreen.vert
  DEPENDS morgana_atmosphere morgana_sky)
