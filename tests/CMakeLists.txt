find_package(doctest REQUIRED)

file(GLOB SCRIPTMOTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(scriptmotion_tests test_main.cpp ${SCRIPTMOTION_TEST_SOURCES})
target_compile_options(scriptmotion_tests PRIVATE ${SCRIPTMOTION_WARNINGS})
target_include_directories(scriptmotion_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/lib)
target_link_libraries(scriptmotion_tests PRIVATE scriptmotion::scriptmotion doctest::doctest)
target_compile_definitions(scriptmotion_tests PRIVATE
  SCRIPTMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCRIPTMOTION_CLI="$<TARGET_FILE:scriptmotion_cli>")
add_dependencies(scriptmotion_tests scriptmotion_cli)
add_test(NAME unit COMMAND scriptmotion_tests)
