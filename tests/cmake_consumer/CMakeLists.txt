# A project that uses shaderbake as a user would: through find_package(shaderbake) after
# install, or through add_subdirectory() on a source tree (SHADERBAKE_SOURCE_DIR set).
cmake_minimum_required(VERSION 3.21)
project(shaderbake_consumer NONE)

if(SHADERBAKE_SOURCE_DIR)
  add_subdirectory(${SHADERBAKE_SOURCE_DIR} shaderbake EXCLUDE_FROM_ALL)
else()
  find_package(shaderbake 0.1 CONFIG REQUIRED)
endif()

set(CONSUMER_TARGETS glsl330 glsl100es CACHE STRING "Targets to build")
shaderbake_add_variants(tracer_variants
  SCENES ${SCENE_DIR}/lite.json ${SCENE_DIR}/pro.json
  TARGETS ${CONSUMER_TARGETS}
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SHADER_DIR ${SHADER_DIR}
  INSTALL_DESTINATION share/consumer/shaders)
