# The gltf_validator tests (tests/CMakeLists.txt): writes specs as glTF and GLB, in variants
# that between them use every glTF option, and runs the Khronos glTF-Validator on all the
# files: the test fails on any error or warning. SUITE chooses the specs:
#   examples  every spec of specs/examples (example 03 starts at 1 s, so its files begin with
#             a hold key at t = 0);
#   scenes    every scene of specs/scenes (when there is that folder), tests/gltf/scene_rig.yaml
#             and scene_crane.yaml, whole, and the rig's slider alone (--body slider: a carried
#             body's world motion, its world path as the line).
# cmake -DSUITE=examples|scenes -DCLI=scriptmotion -DNODE=node -DMODULES=node_modules -DSOURCE=repo -DWORK=dir -P this
foreach(var SUITE CLI NODE MODULES SOURCE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "validate_specs.cmake: -D${var}=... is missing")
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

# spec|extra options|file name suffix ("-": none)
if(SUITE STREQUAL "examples")
  file(GLOB specs "${SOURCE}/specs/examples/*.yaml")
elseif(SUITE STREQUAL "scenes")
  file(GLOB specs "${SOURCE}/specs/scenes/*.yaml")
else()
  message(FATAL_ERROR "validate_specs.cmake: SUITE is examples or scenes, not '${SUITE}'")
endif()
list(SORT specs)
set(runs "")
foreach(spec IN LISTS specs)
  list(APPEND runs "${spec}|-|-")
endforeach()
if(SUITE STREQUAL "scenes")
  list(APPEND runs "${SOURCE}/tests/gltf/scene_rig.yaml|-|-" "${SOURCE}/tests/gltf/scene_crane.yaml|-|-"
       "${SOURCE}/tests/gltf/scene_rig.yaml|--body slider|.slider")
endif()
set(files "")
foreach(run IN LISTS runs)
  string(REPLACE "|" ";" run_parts "${run}")
  list(GET run_parts 0 spec)
  list(GET run_parts 1 extra)
  list(GET run_parts 2 suffix)
  if(extra STREQUAL "-")
    set(extra "")
  endif()
  if(suffix STREQUAL "-")
    set(suffix "")
  endif()
  separate_arguments(extra UNIX_COMMAND "${extra}")
  get_filename_component(name "${spec}" NAME_WE)
  foreach(variant IN LISTS variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 label)
    list(GET parts 1 extension)
    list(GET parts 2 options)
    separate_arguments(options UNIX_COMMAND "${options}")
    set(out "${WORK}/${name}${suffix}.${label}.${extension}")
    execute_process(COMMAND "${CLI}" eval "${spec}" ${options} ${extra} -o "${out}"
                    RESULT_VARIABLE status ERROR_VARIABLE error)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "scriptmotion eval ${spec} ${options} ${extra} failed (${status}): ${error}")
    endif()
    list(APPEND files "${out}")
  endforeach()
endforeach()
if(NOT files)
  message(FATAL_ERROR "validate_specs.cmake: no spec for SUITE ${SUITE}")
endif()

execute_process(COMMAND "${NODE}" "${SOURCE}/tests/gltf/validate.mjs" "${MODULES}" ${files} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "glTF-Validator: errors or warnings (status ${status}), see above")
endif()
