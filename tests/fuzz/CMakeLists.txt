# The libFuzzer target (clang only): configure with -DSCRIPTMOTION_FUZZ=ON and CXX=clang++.
add_executable(fuzz_spec fuzz_spec.cpp)
target_compile_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_spec PRIVATE scriptmotion::scriptmotion)
