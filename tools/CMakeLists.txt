find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
# Image files for the CLI and the tests (docs/design.md §12: OIIO through pkg-config).
add_library(morgana_image_io STATIC image_io/image_io.cpp)
target_include_directories(morgana_image_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/image_io)
target_link_libraries(morgana_image_io PUBLIC morgana_engine PRIVATE PkgConfig::OpenImageIO)

if(NOT MORGANA_BUILD_TOOLS)
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(glfw3 3.3 REQUIRED)
# Dear ImGui from Debian's libimgui-dev: the library, and its GLFW and Vulkan backends, which the package ships
# only as sources among its examples; the demo compiles those two.
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
set(MORGANA_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "folder with Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp")
set(imgui_backend_sources ${MORGANA_IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${MORGANA_IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
foreach(source IN LISTS imgui_backend_sources)
  if(NOT EXISTS ${source})
    message(FATAL_ERROR "Dear ImGui backend source ${source} not found: install libimgui-dev (tools/setup.sh) "
                        "or set MORGANA_IMGUI_BACKENDS to the folder holding imgui_impl_glfw.cpp and imgui_impl_vulkan.cpp")
  endif()
endforeach()
add_library(morgana_imgui_backends STATIC ${imgui_backend_sources})
target_include_directories(morgana_imgui_backends PUBLIC ${imgui_INCLUDEDIR}/backends)
target_link_libraries(morgana_imgui_backends PUBLIC PkgConfig::imgui Vulkan::Vulkan glfw)

# The demo window (GLFW surface, swapchain, frames in flight, the panel, keys, captures) for `morgana demo`.
file(GLOB demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/demo/window/*.cpp)
add_library(morgana_demo STATIC ${demo_sources})
target_include_directories(morgana_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/demo/window)
target_link_libraries(morgana_demo PUBLIC morgana::morgana morgana_image_io PRIVATE glfw morgana_imgui_backends)
target_compile_options(morgana_demo PRIVATE ${MORGANA_WARNINGS})
# cli/<group>/*.cpp: one folder per command group, added by cli/main.cpp; cli/common: what several groups share.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*/*.cpp)
add_executable(morgana_cli ${command_sources})
set_target_properties(morgana_cli PROPERTIES OUTPUT_NAME morgana RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(morgana_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(morgana_cli PRIVATE morgana::morgana morgana_testkit CLI11::CLI11 nlohmann_json::nlohmann_json morgana_image_io morgana_demo)
target_compile_options(morgana_cli PRIVATE ${MORGANA_WARNINGS})
install(TARGETS morgana_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The plot script lies at the same place relative to the executable in the build tree (bin/ -> share/morgana/) and
# in the install prefix, so `morgana` finds it from its own path, never from the source tree.
install(PROGRAMS cli/common/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/morgana)
file(RELATIVE_PATH plot_script_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/morgana/plot.py)
cmake_path(ABSOLUTE_PATH plot_script_from_bindir BASE_DIRECTORY ${CMAKE_BINARY_DIR}/bin NORMALIZE
           OUTPUT_VARIABLE plot_script_in_build_tree)
configure_file(cli/common/plot.py ${plot_script_in_build_tree} COPYONLY)
target_compile_definitions(morgana_cli PRIVATE MORGANA_PLOT_SCRIPT_FROM_BINDIR="${plot_script_from_bindir}")
