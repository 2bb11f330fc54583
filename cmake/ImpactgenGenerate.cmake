# impactgen_generate(<target> MODELS <model.toml>... [OUTPUT_DIR <dir>]
#                    [STRATEGY auto|cofactor|qr] [SUFFIX <suffix>])
#
# Runs impactgen at build time on each model file and exposes the generated headers through the
# INTERFACE library <target> (include it with #include "<model file stem><suffix>.hpp"; the
# namespace is the model's name plus <suffix>). Each header is rebuilt when its model file or
# the impactgen binary changes. STRATEGY defaults to auto (see docs/generated-api.md).
function(impactgen_generate target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;STRATEGY;SUFFIX" "MODELS" ${ARGN})
  if(NOT ARG_MODELS)
    message(FATAL_ERROR "impactgen_generate(${target}): no MODELS given")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()
  set(options "")
  if(ARG_STRATEGY)
    list(APPEND options --strategy "${ARG_STRATEGY}")
  endif()
  if(ARG_SUFFIX)
    list(APPEND options --suffix "${ARG_SUFFIX}")
  endif()
  set(headers "")
  foreach(model IN LISTS ARG_MODELS)
    get_filename_component(model_path "${model}" ABSOLUTE)
    get_filename_component(stem "${model}" NAME_WE)
    set(header "${ARG_OUTPUT_DIR}/${stem}${ARG_SUFFIX}.hpp")
    add_custom_command(
      OUTPUT "${header}"
      COMMAND impactgen generate "${model_path}" -o "${ARG_OUTPUT_DIR}" ${options}
      DEPENDS "${model_path}" impactgen
      COMMENT "impactgen: generating ${stem}${ARG_SUFFIX}.hpp"
      VERBATIM)
    list(APPEND headers "${header}")
  endforeach()
  set_source_files_properties(${headers} PROPERTIES GENERATED TRUE)
  add_library(${target} INTERFACE ${headers})
  target_include_directories(${target} INTERFACE "${ARG_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE impactgen::runtime_headers)
endfunction()
