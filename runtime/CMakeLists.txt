# The runtime: loads and runs variants on a host. It links GL hosts and GLM only, never the
# compiler libraries, so an application shipping pre-built variants stays small.
add_library(shaderbake_runtime STATIC
  file_input.cpp
  gl_api.cpp
  gl_program.cpp
  gl_version.cpp
  camera.cpp
  frame.cpp
  variant_manifest.cpp
  variant_select.cpp
  file_output.cpp
  json_text.cpp
  live_settings.cpp
  tracer_program.cpp
)
target_include_directories(shaderbake_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(shaderbake_runtime PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake_runtime PUBLIC glm::glm nlohmann_json::nlohmann_json
  OpenSSL::Crypto PkgConfig::STB PNG::PNG)

# hosts/: offscreen GL contexts (OSMesa, EGL surfaceless) for the tool, the tests and headless
# renders. A library of its own, so that an SDL or browser application does not link them.
# libOSMesa and libEGL are opened at run time, not linked (hosts/host_library.h says why): only
# their headers are used here.
add_library(shaderbake_hosts STATIC hosts/osmesa_host.cpp hosts/egl_host.cpp
  hosts/render_target.cpp hosts/host_library.cpp hosts/host_factory.cpp)
target_compile_options(shaderbake_hosts PRIVATE ${SB_WARNINGS})
target_include_directories(shaderbake_hosts PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(shaderbake_hosts PRIVATE
  $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_COMPILE_DEFINITIONS>
  $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(shaderbake_hosts PUBLIC shaderbake_runtime ${CMAKE_DL_LIBS})

# The interactive viewer: SDL2 window and input on top of the runtime (still no compiler libs).
add_executable(shaderbake-viewer viewer/viewer.cpp)
target_compile_options(shaderbake-viewer PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake-viewer PRIVATE shaderbake_runtime SDL2::SDL2 CLI11::CLI11)
