# The benchmark program (scripts/bench). Built in CI, never timed there.
add_executable(scriptmotion_bench bench.cpp)
target_compile_options(scriptmotion_bench PRIVATE ${SCRIPTMOTION_WARNINGS})
target_link_libraries(scriptmotion_bench PRIVATE scriptmotion::scriptmotion)
target_include_directories(scriptmotion_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/lib)
target_compile_definitions(scriptmotion_bench PRIVATE
  SCRIPTMOTION_CLI="$<TARGET_FILE:scriptmotion_cli>"
  SCRIPTMOTION_BENCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference_path.txt")
