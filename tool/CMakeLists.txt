configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/core/version.h @ONLY)

# The core library: every pipeline stage, one source file each, and what they stand on. The CLI,
# the developer tools and the tests link it; an application shipping variants links only
# shaderbake_runtime. Headers are included by folder ("pipeline/bake.h").
add_library(shaderbake_core STATIC
  # core/: what every stage uses (diagnostics, files, the located JSON reader, images, the
  # source text and its map).
  core/diagnostics.cpp
  core/depfile.cpp
  core/fsutil.cpp
  core/json_source.cpp
  core/image.cpp
  core/source_map.cpp
  # store/: content-addressed blobs in a folder or on a Bazel remote-cache server (core only).
  store/directory_store.cpp
  store/http_store.cpp
  store/action_cache.cpp
  # scene/: the scene file, its layout as rows, the generated textures.
  scene/scene.cpp
  scene/scene_layout.cpp
  scene/textures.cpp
  scene/bvh.cpp
  # glsl/: GLSL text tools (tokenizer, float literals, exact size rewrites, minifier).
  glsl/glsl_literal.cpp
  glsl/compact.cpp
  glsl/glsl_lexer.cpp
  glsl/minify.cpp
  # pipeline/: bake -> glslang -> spirv-opt -> SPIRV-Cross -> fix-ups -> validate.
  pipeline/target.cpp
  pipeline/features.cpp
  pipeline/preprocess.cpp
  pipeline/bake.cpp
  pipeline/bake_bvh.cpp
  pipeline/bake_data.cpp
  pipeline/bake_tables.cpp
  pipeline/primitives.cpp
  pipeline/spirv_compile.cpp
  pipeline/optimize.cpp
  pipeline/emit.cpp
  pipeline/fixups.cpp
  pipeline/validate.cpp
  pipeline/pipeline.cpp
  # build/: outputs, manifest and the content-addressed cache.
  build/manifest.cpp
  build/build.cpp
  build/cache.cpp
  # render/: a shader on an OSMesa or EGL host, and the images it gives.
  render/render.cpp
  # reference/: the float64 CPU tracer, the yardstick for every variant.
  reference/reference.cpp
)
target_include_directories(shaderbake_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(shaderbake_core PRIVATE
  SHADERBAKE_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders_src")
target_compile_options(shaderbake_core PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake_core PUBLIC nlohmann_json::nlohmann_json glm::glm shaderbake_runtime
  shaderbake_hosts PkgConfig::STB glslang::glslang glslang::SPIRV
  glslang::glslang-default-resource-limits SPIRV-Tools-opt spirv-cross-glsl spirv-cross-core
  Threads::Threads OpenSSL::Crypto CURL::libcurl)

# gpu/: AMD's compiler (ACO) through RADV's null device, a proxy for what a GPU makes of a
# variant. libvulkan.so.1 is opened at run time (dlopen), so only the headers (libvulkan-dev)
# are needed to build; without them the stage is built out and says so when asked to measure.
find_path(SB_VULKAN_INCLUDE_DIR vulkan/vulkan.h)
if(SB_VULKAN_INCLUDE_DIR)
  set(SB_GPU_HOST_SOURCES gpu/vulkan_host.cpp gpu/vulkan_pipeline.cpp)
else()
  message(STATUS "vulkan/vulkan.h not found (libvulkan-dev): shaderbake gpustats is built out")
  set(SB_GPU_HOST_SOURCES gpu/vulkan_unavailable.cpp)
endif()
add_library(shaderbake_gpu STATIC
  gpu/gpustats.cpp
  gpu/vulkan_spirv.cpp
  ${SB_GPU_HOST_SOURCES}
)
target_compile_options(shaderbake_gpu PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake_gpu PUBLIC shaderbake_core)

# devtools/: what developers of shaders use beside the pipeline (the report, the Khronos CLI
# baseline, the loopback server for the WebGL viewer). A library of its own, so that linking
# the core does not link an HTTP server. `serve` is on Debian's cpp-httplib
# (libcpp-httplib-dev; its pkg-config flags select the library's compiled ABI).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(shaderbake_devtools STATIC
  devtools/cli_baseline.cpp
  devtools/collect.cpp
  devtools/field_record.cpp
  devtools/field_report.cpp
  devtools/report.cpp
  devtools/report_conclusions.cpp
  devtools/report_format.cpp
  devtools/report_gpu.cpp
  devtools/report_measure.cpp
  devtools/report_plan.cpp
  devtools/references.cpp
  devtools/report_writers.cpp
  devtools/selftest.cpp
  devtools/serve.cpp
)
target_compile_options(shaderbake_devtools PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake_devtools PUBLIC shaderbake_gpu shaderbake_core PRIVATE PkgConfig::HTTPLIB)

# cli/: the thin executable, one file per command.
add_executable(shaderbake
  cli/main.cpp
  cli/commands.cpp
  cli/bake_command.cpp
  cli/cli_args.cpp
  cli/cache_args.cpp
  cli/command_context.cpp
  cli/render_command.cpp
  cli/compile_command.cpp
  cli/build_command.cpp
  cli/compare_command.cpp
  cli/reference_command.cpp
  cli/report_command.cpp
  cli/manifest_command.cpp
  cli/serve_command.cpp
  cli/gpustats_command.cpp
  cli/selftest_command.cpp
)
target_compile_options(shaderbake PRIVATE ${SB_WARNINGS})
target_link_libraries(shaderbake PRIVATE shaderbake_devtools CLI11::CLI11)
target_compile_definitions(shaderbake PRIVATE SHADERBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
