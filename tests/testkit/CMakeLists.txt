# morgana_testkit: what tests and tools need to run the library offline and look at its results, kept out of the
# installed morgana::* targets: offline submission and readback, the harnesses that render one module alone (sky
# texture reader, offline sun renderer, surface preview, smoke graph, render_offline), the GPU FFT benchmark, and
# the CPU reference of the wave field and its statistics (FFTW: GPL, so never linked by the library).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
# FFTW's threads library has no pkg-config file of its own; it sits next to libfftw3f.
find_library(FFTW3F_THREADS_LIBRARY fftw3f_threads HINTS ${FFTW3F_LIBRARY_DIRS} REQUIRED)

add_library(morgana_testkit STATIC
  src/offline.cpp
  src/readback.cpp
  src/render_offline.cpp
  src/smoke.cpp
  src/sky_texture_reader.cpp
  src/sun_offline.cpp
  src/surface_preview.cpp
  src/wave_field.cpp
  src/wave_statistics.cpp
  src/gpu_wave_field.cpp
  src/fft_benchmark.cpp
  src/host_box.cpp
  src/reference_pass.cpp)
target_include_directories(morgana_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The preview and the wave-field reference use the ocean module's own uniform block and shared-formula wrapper.
target_include_directories(morgana_testkit PRIVATE ${PROJECT_SOURCE_DIR}/modules/ocean/src)
# FFTW in double is public: the GPU tests check their own spectra with it too.
target_link_libraries(morgana_testkit PUBLIC morgana::morgana PkgConfig::FFTW3
  PRIVATE PkgConfig::FFTW3F ${FFTW3F_THREADS_LIBRARY} Threads::Threads)
target_compile_options(morgana_testkit PRIVATE ${MORGANA_WARNINGS})
morgana_add_shaders(morgana_testkit
  ${PROJECT_SOURCE_DIR}/shaders/common/fullscreen.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ocean_preview_sky.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/sky_probe.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/smoke/smoke_pattern.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/smoke/smoke_composite.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/host/host_box.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/host/host_box.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/reference/reference_pass.frag)
