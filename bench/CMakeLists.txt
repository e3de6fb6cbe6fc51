# The compile pipeline's benchmark: reported in bench/results/pipeline.md, never
# asserted. Run it with bench/pipeline.sh.
add_executable(pipeline_bench pipeline_bench.cpp)
target_compile_options(pipeline_bench PRIVATE ${SB_WARNINGS})
target_link_libraries(pipeline_bench PRIVATE shaderbake_devtools)
target_compile_definitions(pipeline_bench PRIVATE
  SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SB_SHADERBAKE_EXE="$<TARGET_FILE:shaderbake>")
add_dependencies(pipeline_bench shaderbake)
