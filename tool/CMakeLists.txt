configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The core library: every pipeline stage, one source file each. The CLI and the tests link it.
add_library(shaderbake_core STATIC
  diagnostics.cpp
  json_source.cpp
  scene.cpp
  preprocess.cpp
  bake.cpp
  fsutil.cpp
  source_map.cpp
  image.cpp
  textures.cpp
  render.cpp
  target.cpp
  spirv_compile.cpp
  optimize.cpp
  emit.cpp
  fixups.cpp
  validate.cpp
  pipeline.cpp
  manifest.cpp
  build.cpp
  cli_baseline.cpp
  report.cpp
  report_writers.cpp
  reference.cpp
)
target_include_directories(shaderbake_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(shaderbake_core PRIVATE
  SHADERBAKE_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders_src")
target_compile_options(shaderbake_core PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake_core PUBLIC nlohmann_json::nlohmann_json glm::glm shaderbake_runtime PkgConfig::STB
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt
  spirv-cross-glsl spirv-cross-core Threads::Threads OpenSSL::Crypto)

add_executable(shaderbake main.cpp commands.cpp cli_args.cpp render_command.cpp compile_command.cpp
  build_command.cpp compare_command.cpp reference_command.cpp report_command.cpp manifest_command.cpp)
target_compile_options(shaderbake PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake PRIVATE shaderbake_core CLI11::CLI11)
target_compile_definitions(shaderbake PRIVATE SHADERBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `shaderbake serve`: a loopback-only static server for the WebGL viewer, on Debian's
# cpp-httplib (libcpp-httplib-dev; its pkg-config flags select the library's compiled ABI).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_sources(shaderbake_core PRIVATE serve.cpp)
target_link_libraries(shaderbake_core PRIVATE PkgConfig::HTTPLIB)
target_sources(shaderbake PRIVATE serve_command.cpp)
