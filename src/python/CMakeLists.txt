# The Python extension scriptmotion._scriptmotion (nanobind) and the pure-Python package
# around it, installed as the component "python" (what pyproject.toml's wheel holds).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nanobind_missing)
if(nanobind_missing)
  message(FATAL_ERROR "SCRIPTMOTION_BUILD_PYTHON needs nanobind for ${Python_EXECUTABLE} (pip install nanobind==3.1.0)")
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_scriptmotion NB_STATIC module.cpp batch.cpp)
# (-Wno-shadow: nanobind's own headers shadow members.)
target_compile_options(_scriptmotion PRIVATE ${SCRIPTMOTION_WARNINGS} -Wno-shadow)
target_link_libraries(_scriptmotion PRIVATE scriptmotion::scriptmotion)

install(TARGETS _scriptmotion LIBRARY DESTINATION scriptmotion COMPONENT python)
install(FILES scriptmotion/__init__.py scriptmotion/_scriptmotion.pyi scriptmotion/py.typed
  DESTINATION scriptmotion COMPONENT python)
