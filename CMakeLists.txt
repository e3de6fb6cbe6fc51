cmake_minimum_required(VERSION 3.21)
project(shaderbake VERSION 0.1.0 LANGUAGES C CXX)

# ccache, when the machine has it, so that several build trees (normal, sanitizer) share work.
find_program(SB_CCACHE ccache)
if(SB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SB_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SHADERBAKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADERBAKE_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
if(SHADERBAKE_SANITIZE)
  # vptr checks need RTTI, which Debian's glslang is built without.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
# libFuzzer targets (fuzz/): clang only, in a build directory of its own, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DSHADERBAKE_FUZZ=ON
#     -DSHADERBAKE_TESTS=OFF && ninja -C build-fuzz fuzz_scene   (bench/fuzz.sh does this)
# Everything is instrumented for coverage and sanitized; the Debian libraries stay GCC-built.
option(SHADERBAKE_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(SHADERBAKE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(PkgConfig REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(CURL REQUIRED)  # the remote cache (tool/store/http_store.cpp)
# PNG files are written with libpng (zlib), read with stb_image.
find_package(PNG REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# The interactive viewer (runtime/viewer) opens its window and GL context through SDL2.
find_package(SDL2 CONFIG REQUIRED)

set(SB_WARNINGS -Wall -Wextra)

# The runtime: what an application links to run shipped variants (no compiler libraries).
add_subdirectory(runtime)
# The tool: the core library with one source file per pipeline stage, and the thin CLI.
add_subdirectory(tool)
# Benchmarks (reported, never asserted): bench/results/.
add_subdirectory(bench)

# shaderbake_add_variants() for projects that add_subdirectory() this one, and the package
# (tool, master shader, function) for those that find_package(shaderbake) after install.
include(cmake/ShaderbakeFunctions.cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shaderbake)
install(TARGETS shaderbake EXPORT shaderbakeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders_src/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shaderbake/shaders_src)
install(DIRECTORY variants/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shaderbake/variants)
install(FILES schema/scene.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/shaderbake/schema)
install(EXPORT shaderbakeTargets NAMESPACE shaderbake:: DESTINATION ${SB_CMAKE_DIR})
configure_package_config_file(cmake/shaderbakeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/shaderbakeConfig.cmake INSTALL_DESTINATION ${SB_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shaderbakeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shaderbakeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/shaderbakeConfigVersion.cmake cmake/ShaderbakeFunctions.cmake
  DESTINATION ${SB_CMAKE_DIR})

if(SHADERBAKE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# Fuzz targets: libFuzzer with SHADERBAKE_FUZZ, else plain drivers the tests run on the seeds.
add_subdirectory(fuzz)
