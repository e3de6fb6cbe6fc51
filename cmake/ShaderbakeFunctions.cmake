# shaderbake_add_variants(): builds shader variants with the shaderbake tool, one custom
# command per variant, so that Ninja and Make rebuild exactly what an edit touched.
#
#   shaderbake_add_variants(NAME
#     SCENES scene.json ...          scene files; a variant is named <scene file stem>-<target>
#     [TARGETS glsl120 ...]          default: every target (SB_KNOWN_TARGETS below)
#     [OUTPUT_DIR dir]               default: ${CMAKE_CURRENT_BINARY_DIR}/NAME
#     [OPT none|size|speed]          default: the tool's (`shaderbake compile --help`)
#     [MINIFY]                       minified output (`--minify`: for the web)
#     [SHADER_DIR dir]               a master shader other than the one installed with the tool
#     [INSTALL_DESTINATION dir]      install() the variant directory (variants, textures, manifest)
#     [NO_DRIVER_CHECK]              validate with glslang only, not with Mesa
#     [CACHE_DIR dir | NO_CACHE]     the tool's content-addressed cache (`--cache`); default:
#                                    ${CMAKE_BINARY_DIR}/shaderbake-cache, shared by every call
#     [CACHE_URL url])               a shared cache under it (`--cache-url`: a Bazel HTTP
#                                    remote cache; README "Shared cache"); default: none, or
#                                    $SHADERBAKE_CACHE_URL when the tool runs
#
# Creates the target NAME (built by default), whose output is OUTPUT_DIR/manifest.json, and sets
# NAME_OUTPUT_DIR in the caller's scope. Each variant's command writes a depfile listing the
# scene and every shader include it read, so editing one include rebuilds its dependants only,
# and a build with nothing changed runs the tool zero times. A variant whose inputs come back
# (a branch switched back, a clean build) is restored from the cache instead of recompiled.

# Functions record the policies in effect where they are defined: depfile paths are rewritten
# for the generator (CMP0116), and DEPFILE works with Make as well as Ninja (CMake >= 3.20).
cmake_policy(PUSH)
cmake_policy(VERSION 3.20)
# Except with Ninja: there CMP0116 has CMake rewrite each depfile, and its rewrite (CMake 3.25)
# drops the escapes of '#' and '$', so a path holding one (SHADER_DIR "sh#arp") made every
# variant rebuild on every no-op build. Ninja reads the tool's depfile (gcc's escaping) itself,
# its target named as Ninja names the output (--MT, below).
if(CMAKE_GENERATOR MATCHES "Ninja")
  cmake_policy(SET CMP0116 OLD)
endif()

function(shaderbake_add_variants NAME)
  cmake_parse_arguments(PARSE_ARGV 1 SB "NO_DRIVER_CHECK;NO_CACHE;MINIFY"
    "OUTPUT_DIR;OPT;SHADER_DIR;INSTALL_DESTINATION;CACHE_DIR;CACHE_URL" "SCENES;TARGETS")
  if(SB_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shaderbake_add_variants(${NAME}): unknown arguments: ${SB_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT SB_SCENES)
    message(FATAL_ERROR "shaderbake_add_variants(${NAME}): SCENES is required")
  endif()
  # The tool's target table (tool/pipeline/target.cpp), in its order; target_test.cpp fails
  # when the two disagree.
  set(SB_KNOWN_TARGETS glsl120 glsl330 glsl100es glsl300es)
  if(NOT SB_TARGETS)
    set(SB_TARGETS ${SB_KNOWN_TARGETS})
  endif()
  foreach(target IN LISTS SB_TARGETS)
    if(NOT target IN_LIST SB_KNOWN_TARGETS)
      set(known ${SB_KNOWN_TARGETS})
      list(POP_BACK known last)
      list(JOIN known ", " known)
      message(FATAL_ERROR "shaderbake_add_variants(${NAME}): unknown target \"${target}\" "
                          "(expected ${known} or ${last})")
    endif()
  endforeach()
  if(NOT SB_OUTPUT_DIR)
    set(SB_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${NAME})
  endif()
  get_filename_component(SB_OUTPUT_DIR "${SB_OUTPUT_DIR}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_BINARY_DIR})
  set(opt_args)
  if(SB_OPT)
    set(opt_args --opt ${SB_OPT})
  endif()
  if(TARGET shaderbake::shaderbake)
    set(tool shaderbake::shaderbake)
  elseif(TARGET shaderbake)
    set(tool shaderbake)
  else()
    message(FATAL_ERROR "shaderbake_add_variants(${NAME}): no shaderbake tool target; use "
                        "find_package(shaderbake) or add_subdirectory() on shaderbake first")
  endif()

  set(extra)
  if(SB_SHADER_DIR)
    get_filename_component(shader_dir "${SB_SHADER_DIR}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND extra --shader-dir ${shader_dir})
  endif()
  if(SB_NO_DRIVER_CHECK)
    list(APPEND extra --no-driver-check)
  endif()
  if(SB_MINIFY)
    list(APPEND extra --minify)
  endif()
  if(NOT SB_NO_CACHE)
    if(NOT SB_CACHE_DIR)
      set(SB_CACHE_DIR ${CMAKE_BINARY_DIR}/shaderbake-cache)
    endif()
    get_filename_component(cache_dir "${SB_CACHE_DIR}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_BINARY_DIR})
    list(APPEND extra --cache ${cache_dir})
  endif()
  if(SB_CACHE_URL)
    list(APPEND extra --cache-url ${SB_CACHE_URL})
  endif()

  # Per-variant manifests and depfiles live in a hidden folder that install() leaves out.
  set(parts_dir ${SB_OUTPUT_DIR}/.shaderbake)
  set(parts)
  foreach(scene IN LISTS SB_SCENES)
    get_filename_component(scene_abs "${scene}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    get_filename_component(stem "${scene}" NAME_WE)
    foreach(target IN LISTS SB_TARGETS)
      set(variant ${stem}-${target})
      set(part ${parts_dir}/${variant}.json)
      set(depfile_target)
      if(CMAKE_GENERATOR MATCHES "Ninja")
        # Ninja names an output under the build tree relative to its top.
        file(RELATIVE_PATH rel ${CMAKE_BINARY_DIR} ${part})
        set(depfile_target --MT ${part})
        if(NOT rel MATCHES "^\\.\\./")
          set(depfile_target --MT ${rel})
        endif()
      endif()
      add_custom_command(OUTPUT ${part}
        COMMAND ${tool} compile --scene ${scene_abs} --target ${target} ${opt_args}
                -o ${SB_OUTPUT_DIR} --manifest ${part} --depfile ${parts_dir}/${variant}.d ${depfile_target} ${extra}
        DEPENDS ${scene_abs} $<TARGET_FILE:${tool}>
        DEPFILE ${parts_dir}/${variant}.d
        COMMENT "shaderbake: compiling ${variant}"
        VERBATIM)
      list(APPEND parts ${part})
    endforeach()
  endforeach()

  set(manifest ${SB_OUTPUT_DIR}/manifest.json)
  add_custom_command(OUTPUT ${manifest}
    COMMAND ${tool} manifest ${parts} -o ${manifest}
    DEPENDS ${parts} $<TARGET_FILE:${tool}>
    COMMENT "shaderbake: ${NAME}/manifest.json"
    VERBATIM)
  add_custom_target(${NAME} ALL DEPENDS ${manifest})
  set(${NAME}_OUTPUT_DIR ${SB_OUTPUT_DIR} PARENT_SCOPE)

  # Nor the temporaries of a write that was killed (".NAME.tmp.HOST.PID.RANDOM", see
  # runtime/file_output.h; hostile_io_test.cpp checks the pattern against that writer's names).
  if(SB_INSTALL_DESTINATION)
    install(DIRECTORY ${SB_OUTPUT_DIR}/ DESTINATION ${SB_INSTALL_DESTINATION}
      PATTERN .shaderbake EXCLUDE PATTERN ".*.tmp.*" EXCLUDE)
  endif()
endfunction()

cmake_policy(POP)
