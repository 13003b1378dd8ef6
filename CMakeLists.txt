cmake_minimum_required(VERSION 3.25)
project(scriptmotion VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCRIPTMOTION_BUILD_TESTS "Build the test suite" ON)
option(SCRIPTMOTION_BUILD_BENCH "Build the benchmark program" ON)
option(SCRIPTMOTION_FUZZ "Build the libFuzzer target (clang)" OFF)
option(SCRIPTMOTION_BUILD_PYTHON "Build the Python module (needs nanobind; pyproject.toml sets it)" OFF)

include(GNUInstallDirs)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Debian's yaml-cpp 0.7 names its target plain yaml-cpp; 0.8 adds yaml-cpp::yaml-cpp.
if(TARGET yaml-cpp::yaml-cpp)
  set(SCRIPTMOTION_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(SCRIPTMOTION_YAML_TARGET yaml-cpp)
endif()

set(SCRIPTMOTION_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# g++ 12 warns falsely on std::string concatenation at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND SCRIPTMOTION_WARNINGS -Wno-restrict)
endif()
# Results must not depend on whether the compiler fuses a*b+c: every target of this project
# (library, CLI, tests, bench, Python module) is compiled without contraction. A directory
# option, not a usage requirement: nothing leaks into a consumer's targets, and the public
# headers hold no arithmetic whose bits a consumer's flags could change (README, "Embedding").
set(SCRIPTMOTION_FP_FLAGS -ffp-contract=off)
add_compile_options(${SCRIPTMOTION_FP_FLAGS})

configure_file(src/include/scriptmotion/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/scriptmotion/version.hpp @ONLY)

file(GLOB_RECURSE SCRIPTMOTION_LIB_SOURCES CONFIGURE_DEPENDS src/lib/*.cpp)
add_library(scriptmotion STATIC ${SCRIPTMOTION_LIB_SOURCES})
add_library(scriptmotion::scriptmotion ALIAS scriptmotion)
target_include_directories(scriptmotion
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src/lib)
# The public headers need C++20 (a consumer with no standard set gets it); nothing else is asked of it.
target_compile_features(scriptmotion PUBLIC cxx_std_20)
target_compile_options(scriptmotion PRIVATE ${SCRIPTMOTION_WARNINGS})
# nlohmann_json is header-only and used inside only: the exported target does not name it.
target_link_libraries(scriptmotion PRIVATE ${SCRIPTMOTION_YAML_TARGET} $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(scriptmotion PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB SCRIPTMOTION_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(scriptmotion_cli ${SCRIPTMOTION_CLI_SOURCES})
set_target_properties(scriptmotion_cli PROPERTIES OUTPUT_NAME scriptmotion)
target_compile_options(scriptmotion_cli PRIVATE ${SCRIPTMOTION_WARNINGS})
target_link_libraries(scriptmotion_cli PRIVATE scriptmotion::scriptmotion CLI11::CLI11)

install(TARGETS scriptmotion scriptmotion_cli
  EXPORT scriptmotionTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/include/scriptmotion DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/scriptmotion/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scriptmotion)
install(FILES man/scriptmotion.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES man/scriptmotion-spec.5 DESTINATION ${CMAKE_INSTALL_MANDIR}/man5)
install(FILES scripts/completion/scriptmotion.bash
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME scriptmotion)

# The CMake package: find_package(scriptmotion) gives scriptmotion::scriptmotion. The library
# is static, so the package config finds again what a consumer must link with it (yaml-cpp).
include(CMakePackageConfigHelpers)
set(SCRIPTMOTION_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/scriptmotion)
install(EXPORT scriptmotionTargets NAMESPACE scriptmotion:: DESTINATION ${SCRIPTMOTION_CMAKE_DIR})
configure_package_config_file(src/scriptmotion-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/scriptmotion-config.cmake INSTALL_DESTINATION ${SCRIPTMOTION_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/scriptmotion-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scriptmotion-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/scriptmotion-config-version.cmake DESTINATION ${SCRIPTMOTION_CMAKE_DIR})

if(SCRIPTMOTION_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()

if(SCRIPTMOTION_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

if(SCRIPTMOTION_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SCRIPTMOTION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
