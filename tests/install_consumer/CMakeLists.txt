# A program embedding scriptmotion, built against an installed copy (tests/install_test.sh).
# Deliberately no CMAKE_CXX_STANDARD and no flags of the package's: find_package and
# target_link_libraries must be all a consumer needs. install_test.sh builds it with several
# compilers' flags (CMAKE_CXX_FLAGS), each time with these warnings as errors, in the installed
# headers too.
cmake_minimum_required(VERSION 3.25)
project(scriptmotion_consumer LANGUAGES CXX)
find_package(scriptmotion 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE scriptmotion::scriptmotion)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Werror)
# Imported headers are system headers by default, whose warnings the compiler hides.
set_target_properties(consumer PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
