# Fuzz targets, one per entry point that takes a user's bytes. With SHADERBAKE_FUZZ=ON (clang,
# a build directory of its own) each links libFuzzer; otherwise each links smoke_main.cpp, a
# plain driver that the test suite runs over the committed seed corpora (corpus/TARGET/).
# bench/fuzz.sh runs the libFuzzer builds for a given time; bench/results/fuzz.md has figures.
set(SB_FUZZ_TARGETS scene bake preprocess manifest serve png)
if(SHADERBAKE_FUZZ)
  # Instrumented, only what the entry points reach: the whole core (the compiler stages, the
  # renderers, the reference tracer) took most of an hour to build under load, for code no
  # fuzzed byte reaches. A link error here means an entry point reaches a new file: add it.
  set(tool ${PROJECT_SOURCE_DIR}/tool)
  add_library(sb_fuzz_core STATIC ${tool}/core/diagnostics.cpp ${tool}/core/fsutil.cpp
    ${tool}/core/json_source.cpp ${tool}/scene/scene.cpp ${tool}/scene/bvh.cpp
    ${tool}/pipeline/preprocess.cpp
    ${tool}/pipeline/bake.cpp ${tool}/pipeline/bake_bvh.cpp ${tool}/pipeline/bake_data.cpp
    ${tool}/pipeline/bake_tables.cpp ${tool}/pipeline/primitives.cpp ${tool}/pipeline/features.cpp
    ${tool}/glsl/glsl_literal.cpp
    ${tool}/scene/scene_layout.cpp ${tool}/core/image.cpp ${PROJECT_SOURCE_DIR}/runtime/file_input.cpp
    ${PROJECT_SOURCE_DIR}/runtime/file_output.cpp ${PROJECT_SOURCE_DIR}/runtime/json_text.cpp
    ${PROJECT_SOURCE_DIR}/runtime/live_settings.cpp ${PROJECT_SOURCE_DIR}/runtime/variant_manifest.cpp)
  target_include_directories(sb_fuzz_core PUBLIC ${tool} ${PROJECT_BINARY_DIR}/tool
    ${PROJECT_SOURCE_DIR})
  target_compile_definitions(sb_fuzz_core PRIVATE
    SHADERBAKE_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders_src")
  # The runtime's file writer encodes PNGs with libpng (runtime/CMakeLists.txt links the same).
  target_link_libraries(sb_fuzz_core PUBLIC nlohmann_json::nlohmann_json glm::glm PkgConfig::STB
    OpenSSL::Crypto PNG::PNG)
  pkg_check_modules(SB_FUZZ_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_library(sb_fuzz_serve STATIC ${tool}/devtools/serve.cpp ${tool}/devtools/collect.cpp
    ${tool}/devtools/field_record.cpp)
  target_link_libraries(sb_fuzz_serve PUBLIC sb_fuzz_core PkgConfig::SB_FUZZ_HTTPLIB)
  foreach(name IN LISTS SB_FUZZ_TARGETS)
    set(SB_FUZZ_LIBS_${name} sb_fuzz_core)
  endforeach()
  set(SB_FUZZ_LIBS_serve sb_fuzz_serve)
else()
  foreach(name IN LISTS SB_FUZZ_TARGETS)
    set(SB_FUZZ_LIBS_${name} shaderbake_core)
  endforeach()
  set(SB_FUZZ_LIBS_manifest shaderbake_runtime)
  set(SB_FUZZ_LIBS_serve shaderbake_devtools)
endif()

foreach(name IN LISTS SB_FUZZ_TARGETS)
  set(SB_FUZZ_SEEDS_${name} ${name})
endforeach()
set(SB_FUZZ_SEEDS_bake scene)  # the baker starts from the parser's seeds

foreach(name IN LISTS SB_FUZZ_TARGETS)
  if(SHADERBAKE_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp smoke_main.cpp)
    if(SHADERBAKE_TESTS)
      add_test(NAME fuzz_smoke.${name}
        COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${SB_FUZZ_SEEDS_${name}})
      set_tests_properties(fuzz_smoke.${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
    endif()
  endif()
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE ${SB_WARNINGS})
  target_link_libraries(fuzz_${name} PRIVATE ${SB_FUZZ_LIBS_${name}})
endforeach()
