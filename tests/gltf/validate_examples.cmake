# The gltf_validator test (tests/CMakeLists.txt): writes every spec of specs/examples as glTF
# and GLB, in variants that between them use every glTF option, and runs the Khronos
# glTF-Validator on all the files: the test fails on any error or warning. Example 03 starts at
# 1 s, so its files begin with a hold key at t = 0.
# cmake -DCLI=scriptmotion -DNODE=node -DMODULES=node_modules -DSOURCE=repo -DWORK=dir -P this
foreach(var CLI NODE MODULES SOURCE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "validate_examples.cmake: -D${var}=... is missing")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# name, extension, eval options
set(variants
  "cubic|gltf|--dt 0.05"
  "cubic|glb|--dt 0.05"
  "linear_line_zup|gltf|--dt 0.05 --interpolation linear --path-line --up z"
  "tolerance_line|glb|--tolerance 1e-4 --path-line"
  "tolerance_linear_zup|gltf|--tolerance 1e-2 --interpolation linear --up z --mesh-size 0.5"
  "two_keys_no_mesh|glb|--samples 2 --no-mesh")

file(GLOB specs "${SOURCE}/specs/examples/*.yaml")
list(SORT specs)
set(files "")
foreach(spec IN LISTS specs)
  get_filename_component(name "${spec}" NAME_WE)
  foreach(variant IN LISTS variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 label)
    list(GET parts 1 extension)
    list(GET parts 2 options)
    separate_arguments(options UNIX_COMMAND "${options}")
    set(out "${WORK}/${name}.${label}.${extension}")
    execute_process(COMMAND "${CLI}" eval "${spec}" ${options} -o "${out}"
                    RESULT_VARIABLE status ERROR_VARIABLE error)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "scriptmotion eval ${spec} ${options} failed (${status}): ${error}")
    endif()
    list(APPEND files "${out}")
  endforeach()
endforeach()

execute_process(COMMAND "${NODE}" "${SOURCE}/tests/gltf/validate.mjs" "${MODULES}" ${files} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "glTF-Validator: errors or warnings (status ${status}), see above")
endif()
