find_package(GTest REQUIRED)
include(GoogleTest)

# Every unit test (unit/FOLDER/: one folder per folder of tool/ and runtime/) and end-to-end
# test (e2e/: the CLI, the goldens, whole builds drawn by the runtime) links the core library,
# as glslc's tests do; support/ holds the helpers they share.
file(GLOB SB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_test.cpp)
add_executable(shaderbake_tests ${SB_TEST_SOURCES})
target_include_directories(shaderbake_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(shaderbake_tests PRIVATE ${SB_WARNINGS})
target_compile_definitions(shaderbake_tests PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SB_SHADERBAKE_EXE="$<TARGET_FILE:shaderbake>"
  SB_VIEWER_EXE="$<TARGET_FILE:shaderbake-viewer>")
target_link_libraries(shaderbake_tests PRIVATE shaderbake_devtools GTest::gtest GTest::gtest_main Threads::Threads)
add_dependencies(shaderbake_tests shaderbake shaderbake-viewer)
gtest_discover_tests(shaderbake_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The floors (tests/layout): no include in tool/ or runtime/ runs back up or forms a loop, by the
# "may use" rules of docs/architecture.md; the self-test shows that the check catches both.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout.includes
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.py
          ${PROJECT_SOURCE_DIR})
add_test(NAME layout.self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.py --self-test)
# Every test name README.md and docs/*.md give exists, and every absolute they state names one.
add_test(NAME layout.claims
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_claims.py
          ${PROJECT_SOURCE_DIR})
add_test(NAME layout.claims_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_claims.py --self-test)
set_tests_properties(layout.includes layout.self_test layout.claims layout.claims_self_test
  PROPERTIES LABELS layout TIMEOUT 60)

# The stability suite (tests/stability/): the shader's own intersection code run under OSMesa
# and judged against the float64 reference, thesis formulas and robust ones side by side.
file(GLOB SB_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
add_executable(shaderbake_stability ${SB_STABILITY_SOURCES})
target_compile_options(shaderbake_stability PRIVATE ${SB_WARNINGS})
target_compile_definitions(shaderbake_stability PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SB_SHADERBAKE_EXE="$<TARGET_FILE:shaderbake>")
target_link_libraries(shaderbake_stability PRIVATE shaderbake_core shaderbake_gensuite GTest::gtest GTest::gtest_main Threads::Threads)
add_dependencies(shaderbake_stability shaderbake)
gtest_discover_tests(shaderbake_stability DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS stability)

# The generated-scene suite (tests/gensuite/): seeded random scenes, each rendered raw and per
# target and compared (optimised against raw: maximum difference 0). The library is shared with
# shaderbake_gensweep, the bench program that runs thousands of seeds (bench/gensuite.sh).
add_library(shaderbake_gensuite STATIC gensuite/scene_gen.cpp gensuite/check.cpp)
target_compile_options(shaderbake_gensuite PRIVATE ${SB_WARNINGS})
target_include_directories(shaderbake_gensuite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shaderbake_gensuite PUBLIC shaderbake_core)
add_executable(shaderbake_gensuite_tests gensuite/gensuite_test.cpp)
target_compile_options(shaderbake_gensuite_tests PRIVATE ${SB_WARNINGS})
target_compile_definitions(shaderbake_gensuite_tests PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SB_SHADERBAKE_EXE="$<TARGET_FILE:shaderbake>")
add_dependencies(shaderbake_gensuite_tests shaderbake)
target_link_libraries(shaderbake_gensuite_tests PRIVATE shaderbake_gensuite GTest::gtest
  GTest::gtest_main Threads::Threads)
gtest_discover_tests(shaderbake_gensuite_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
  LABELS gensuite)
add_executable(shaderbake_gensweep gensuite/sweep_main.cpp)
target_compile_options(shaderbake_gensweep PRIVATE ${SB_WARNINGS})
target_compile_definitions(shaderbake_gensweep PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SB_SHADERBAKE_EXE="$<TARGET_FILE:shaderbake>")
add_dependencies(shaderbake_gensweep shaderbake)
target_link_libraries(shaderbake_gensweep PRIVATE shaderbake_gensuite)

# The field self-test through the CLI (tests/field/field_test.py): every native host here
# writes a record and `report --field` merges them; broken variants are failure entries;
# hostile records are refused.
foreach(part hosts broken records)
  add_test(NAME field.${part}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/field/field_test.py
      $<TARGET_FILE:shaderbake> ${PROJECT_SOURCE_DIR} ${part})
  set_tests_properties(field.${part} PROPERTIES LABELS field TIMEOUT 600)
endforeach()

# The report's page opens in headless Chromium without console errors and shows its plots.
add_test(NAME report.html
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/run.sh $<TARGET_FILE:shaderbake>)
set_tests_properties(report.html PROPERTIES TIMEOUT 600 LABELS report)

# A consumer project builds variants through shaderbake_add_variants(), as another project
# would: after install through find_package (Ninja), and through add_subdirectory (Make).
foreach(mode find_package add_subdirectory)
  add_test(NAME cmake_consumer.${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer/run.sh ${mode} ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode})
  set_tests_properties(cmake_consumer.${mode} PROPERTIES TIMEOUT 900 LABELS cmake)
endforeach()

# Depfiles through an odd folder name read back by Ninja, and install() leaving out a killed
# write's temporaries (issue 28): one variant, glslang only, a few seconds.
add_test(NAME cmake_hostile
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_hostile/run.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:shaderbake> ${CMAKE_CURRENT_BINARY_DIR}/cmake-hostile)
set_tests_properties(cmake_hostile PROPERTIES TIMEOUT 300 LABELS cmake)

# The WebGL runtime, the viewer and `shaderbake serve` in Debian's headless Chromium
# (tests/web: node's test runner with playwright-core; scripts/test.sh runs `npm ci` there).
# web.variants builds the variants web.viewer serves; web.viewer takes both cores (SwiftShader)
# and is labelled browser: it checks rendering, not memory, and the ASan run leaves it out
# (under Debug+ASan each of its OSMesa references took a minute instead of seconds); web.serve
# runs the server in both builds.
set(SB_WEB_DIR ${CMAKE_CURRENT_BINARY_DIR}/web)
find_program(SB_NODE_EXECUTABLE node)
# The WebGL variants: lite and pro, and grid (tests/web/scenes), whose geometry is a data
# texture walked through its BVH.
add_test(NAME web.variants
  COMMAND shaderbake build --matrix ${CMAKE_CURRENT_SOURCE_DIR}/web/variants.json
          -o ${SB_WEB_DIR}/variants)
set_tests_properties(web.variants PROPERTIES FIXTURES_SETUP web_variants TIMEOUT 900
  LABELS "web;browser")
foreach(suite serve viewer runtime field)
  if(SB_NODE_EXECUTABLE)
    add_test(NAME web.${suite}
      COMMAND ${SB_NODE_EXECUTABLE} --test --test-reporter=spec
              ${CMAKE_CURRENT_SOURCE_DIR}/web/${suite}.test.mjs
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/web)
  else()
    add_test(NAME web.${suite} COMMAND ${CMAKE_COMMAND} -E echo "node is not installed")
    set_tests_properties(web.${suite} PROPERTIES WILL_FAIL ON)
  endif()
  set_tests_properties(web.${suite} PROPERTIES LABELS web TIMEOUT 1200 ENVIRONMENT
    "SB_SHADERBAKE_EXE=$<TARGET_FILE:shaderbake>;SB_SOURCE_DIR=${PROJECT_SOURCE_DIR};SB_WEB_VARIANTS_DIR=${SB_WEB_DIR}/variants;SB_WEB_WORK_DIR=${SB_WEB_DIR}/work-${suite}")
endforeach()
set_tests_properties(web.viewer PROPERTIES FIXTURES_REQUIRED web_variants PROCESSORS 2
  LABELS "web;browser")
# The field self-test in Chromium renders on SwiftShader and builds its own variants with
# reference images (OSMesa): a rendering check, left out of the ASan run as web.viewer is.
set_tests_properties(web.field PROPERTIES PROCESSORS 2 LABELS "web;browser")
