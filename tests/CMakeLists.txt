find_package(doctest REQUIRED)

file(GLOB SCRIPTMOTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(scriptmotion_tests test_main.cpp ${SCRIPTMOTION_TEST_SOURCES})
target_compile_options(scriptmotion_tests PRIVATE ${SCRIPTMOTION_WARNINGS})
target_include_directories(scriptmotion_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/lib)
target_link_libraries(scriptmotion_tests PRIVATE scriptmotion::scriptmotion doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(scriptmotion_tests PRIVATE
  SCRIPTMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCRIPTMOTION_CLI="$<TARGET_FILE:scriptmotion_cli>")
add_dependencies(scriptmotion_tests scriptmotion_cli)

# Preloaded by test_output_files.cpp to play a file system without O_TMPFILE. Built without the
# sanitizers, so that it brings no sanitizer runtime of its own into the tool's process.
add_library(scriptmotion_no_o_tmpfile MODULE no_o_tmpfile.cpp)
target_compile_options(scriptmotion_no_o_tmpfile PRIVATE -fno-sanitize=all)
target_link_options(scriptmotion_no_o_tmpfile PRIVATE -fno-sanitize=all)
target_link_libraries(scriptmotion_no_o_tmpfile PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(scriptmotion_tests PRIVATE
  SCRIPTMOTION_NO_O_TMPFILE="$<TARGET_FILE:scriptmotion_no_o_tmpfile>")
add_dependencies(scriptmotion_tests scriptmotion_no_o_tmpfile)
add_test(NAME unit COMMAND scriptmotion_tests)

# The golden numbers, recomputed independently with scipy (scripts/test passes the Python of
# its virtual environment; without one the test is not defined).
set(SCRIPTMOTION_PYTHON "" CACHE FILEPATH "Python with numpy, scipy and PyYAML for the reference checks")
if(SCRIPTMOTION_PYTHON)
  add_test(NAME golden_independent
    COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/check_golden.py ${PROJECT_SOURCE_DIR})
  add_test(NAME json_schema
    COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/check_schema.py ${PROJECT_SOURCE_DIR})
  # Scenes: the composition and look_at formulas at 50 digits (tests/math/scene_math.md), and
  # every scene example composed in Python from eval's per-body output (--frame parent).
  add_test(NAME scene_math COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/math/check_scene.py)
  add_test(NAME scene_independent
    COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scene_independent.py $<TARGET_FILE:scriptmotion_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scene_independent PROPERTIES SKIP_RETURN_CODE 77)
  # Progress on standard error under a pseudo-terminal, and absent without one (scriptmotion(1) PROGRESS).
  add_test(NAME progress_terminal
    COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/progress_terminal.py $<TARGET_FILE:scriptmotion_cli> ${PROJECT_SOURCE_DIR})
  # timing.fastest against TOPP-RA and Ruckig (pinned in scripts/requirements.txt), 50 random
  # paths and 50 random straight lines.
  add_test(NAME fastest_anchors
    COMMAND ${SCRIPTMOTION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fastest/anchors.py $<TARGET_FILE:scriptmotion_cli>)
endif()

# cmake --install, then a consumer project built with find_package(scriptmotion).
add_test(NAME install_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# examples/bullet built against an installed copy and run on examples 02 and 10 (its test.sh);
# defined where pkg-config finds Bullet (Debian libbullet-dev, which scripts/test installs).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SCRIPTMOTION_BULLET QUIET bullet)
endif()
if(SCRIPTMOTION_BULLET_FOUND)
  add_test(NAME bullet_example
    COMMAND ${PROJECT_SOURCE_DIR}/examples/bullet/test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Both run cmake --install on this build folder (its install_manifest.txt): one at a time.
  set_tests_properties(install_consumer bullet_example PROPERTIES RESOURCE_LOCK cmake_install_of_the_build)
endif()

add_test(NAME bash_completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:scriptmotion_cli>)

add_test(NAME man_pages COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_test.sh $<TARGET_FILE:scriptmotion_cli> ${PROJECT_SOURCE_DIR})

# glTF and GLB output of every example (gltf_validator) and every scene (gltf_validator_scenes)
# checked by the Khronos glTF-Validator: no error and no warning (tests/gltf/validate_specs.cmake).
# scripts/test installs the validator pinned by tests/gltf/package-lock.json with npm ci and
# passes its node_modules; without it the tests are not defined.
set(SCRIPTMOTION_NODE_MODULES "" CACHE PATH "node_modules holding npm's gltf-validator, for the glTF validation test")
if(SCRIPTMOTION_NODE_MODULES)
  find_program(SCRIPTMOTION_NODE node REQUIRED)
  function(add_gltf_validator_test name suite)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DSUITE=${suite} -DCLI=$<TARGET_FILE:scriptmotion_cli> -DNODE=${SCRIPTMOTION_NODE}
              -DMODULES=${SCRIPTMOTION_NODE_MODULES} -DSOURCE=${PROJECT_SOURCE_DIR}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate_specs.cmake)
  endfunction()
  add_gltf_validator_test(gltf_validator examples)
  add_gltf_validator_test(gltf_validator_scenes scenes)
endif()

# `scriptmotion plot`: the figures of the four article examples are valid XML (xmllint, Debian
# libxml2-utils) and render without error (rsvg-convert, Debian librsvg2-bin). Each test is
# defined only where its tool is installed.
find_program(SCRIPTMOTION_XMLLINT xmllint)
find_program(SCRIPTMOTION_RSVG_CONVERT rsvg-convert)
# The fastest timing's figure has its limit panels too.
foreach(entry examples/01_simple_constant_speed examples/02_simple_ease_in_out examples/03_advanced_constant_speed
              examples/04_advanced_ease_in_out fastest/feeder_fastest)
  get_filename_component(example ${entry} NAME)
  set(svg ${CMAKE_CURRENT_BINARY_DIR}/plot_${example}.svg)
  add_test(NAME plot_${example}
    COMMAND scriptmotion_cli plot ${PROJECT_SOURCE_DIR}/specs/${entry}.yaml -o ${svg})
  set_tests_properties(plot_${example} PROPERTIES FIXTURES_SETUP plot_${example})
  if(SCRIPTMOTION_XMLLINT)
    add_test(NAME plot_xmllint_${example} COMMAND ${SCRIPTMOTION_XMLLINT} --noout ${svg})
    set_tests_properties(plot_xmllint_${example} PROPERTIES FIXTURES_REQUIRED plot_${example})
  endif()
  if(SCRIPTMOTION_RSVG_CONVERT)
    add_test(NAME plot_rsvg_${example}
      COMMAND ${SCRIPTMOTION_RSVG_CONVERT} -o ${CMAKE_CURRENT_BINARY_DIR}/plot_${example}.png ${svg})
    set_tests_properties(plot_rsvg_${example} PROPERTIES FIXTURES_REQUIRED plot_${example})
  endif()
endforeach()
