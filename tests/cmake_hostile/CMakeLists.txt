# shaderbake_add_variants() on a master shader in a folder named with '#', '$' and a space
# (issue 28), with the tool as an imported executable: run.sh builds it with Ninja, checks
# that a second build does nothing, and installs it.
cmake_minimum_required(VERSION 3.21)
project(shaderbake_hostile NONE)

add_executable(shaderbake IMPORTED)
set_target_properties(shaderbake PROPERTIES IMPORTED_LOCATION ${SHADERBAKE_EXE})
include(${SHADERBAKE_SOURCE_DIR}/cmake/ShaderbakeFunctions.cmake)
shaderbake_add_variants(odd
  SCENES ${SCENE}
  TARGETS glsl330
  SHADER_DIR ${SHADER_DIR}
  NO_DRIVER_CHECK
  NO_CACHE
  INSTALL_DESTINATION share/odd)
