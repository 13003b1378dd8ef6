# The libFuzzer target (clang only): configure with -DSCRIPTMOTION_FUZZ=ON and CXX=clang++.
# The library gets libFuzzer's coverage instrumentation too (fuzzer-no-link: the hooks without
# libFuzzer's main), or the fuzzer sees only the edges of fuzz_spec.cpp and mutates blind.
target_compile_options(scriptmotion PRIVATE -fsanitize=fuzzer-no-link)
add_executable(fuzz_spec fuzz_spec.cpp)
target_compile_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_spec PRIVATE scriptmotion::scriptmotion)
