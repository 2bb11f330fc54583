# impactgen_generate(<target> MODELS <model.toml>... [OUTPUT_DIR <dir>]
#                    [STRATEGY auto|cofactor|qr|householder] [SUFFIX <suffix>]
#                    [CONTACTS <contact>...] [IMPACTS <set>...] [FREEZE <param>[=<value>]...])
#
# Runs impactgen at build time on each model file and exposes the generated headers through the
# INTERFACE library <target> (include them as "<model file stem><suffix>.hpp"; the namespace is
# the model's name plus <suffix>), which carries impactgen::runtime_headers. CONTACTS and
# IMPACTS keep only the routines of those contacts and impact sets; FREEZE folds parameters into
# the code as exact constants (see `impactgen --help`). STRATEGY defaults to auto.
#
# The generator is, in this order: the IMPACTGEN_EXECUTABLE cache variable (a host impactgen,
# for cross-compiling), the impactgen::impactgen target (built in this tree, or imported by
# find_package(impactgen)), or `impactgen` on the host PATH.
#
# A header depends on its model file's content, the options and the generator: impactgen
# rewrites a header only when its text changes, and a stamp file records each run, so touching a
# model regenerates once and recompiles nothing.
set(_impactgen_generate_dir "${CMAKE_CURRENT_LIST_DIR}")

# sets <out_command> and <out_depends> to how the build runs the generator
function(_impactgen_generator out_command out_depends)
  if(IMPACTGEN_EXECUTABLE)
    set(${out_command} "${IMPACTGEN_EXECUTABLE}" PARENT_SCOPE)
    set(${out_depends} "${IMPACTGEN_EXECUTABLE}" PARENT_SCOPE)
    return()
  endif()
  if(TARGET impactgen::impactgen)
    get_target_property(imported impactgen::impactgen IMPORTED)
    set(${out_command} "$<TARGET_FILE:impactgen::impactgen>" PARENT_SCOPE)
    if(imported)
      set(${out_depends} "$<TARGET_FILE:impactgen::impactgen>" PARENT_SCOPE)
    else()
      get_target_property(real impactgen::impactgen ALIASED_TARGET)
      set(${out_depends} "${real}" PARENT_SCOPE)  # target- and file-level dependency
    endif()
    return()
  endif()
  find_program(IMPACTGEN_HOST_EXECUTABLE impactgen NO_CMAKE_FIND_ROOT_PATH)
  if(NOT IMPACTGEN_HOST_EXECUTABLE)
    message(FATAL_ERROR
            "impactgen_generate: no generator. Set IMPACTGEN_EXECUTABLE to a host impactgen, or "
            "find_package(impactgen) from a host install (impactgen_DIR=<prefix>/lib/cmake/"
            "impactgen).")
  endif()
  set(${out_command} "${IMPACTGEN_HOST_EXECUTABLE}" PARENT_SCOPE)
  set(${out_depends} "${IMPACTGEN_HOST_EXECUTABLE}" PARENT_SCOPE)
endfunction()

function(impactgen_generate target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;STRATEGY;SUFFIX" "MODELS;CONTACTS;IMPACTS;FREEZE"
                        ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "impactgen_generate(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_MODELS)
    message(FATAL_ERROR "impactgen_generate(${target}): no MODELS given")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()
  get_filename_component(ARG_OUTPUT_DIR "${ARG_OUTPUT_DIR}" ABSOLUTE
                         BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(options "")
  if(ARG_STRATEGY)
    list(APPEND options --strategy "${ARG_STRATEGY}")
  endif()
  if(ARG_SUFFIX)
    list(APPEND options --suffix "${ARG_SUFFIX}")
  endif()
  foreach(contact IN LISTS ARG_CONTACTS)
    list(APPEND options --contact "${contact}")
  endforeach()
  foreach(set IN LISTS ARG_IMPACTS)
    list(APPEND options --impact "${set}")
  endforeach()
  foreach(param IN LISTS ARG_FREEZE)
    list(APPEND options --freeze "${param}")
  endforeach()
  _impactgen_generator(generator generator_depends)

  set(stamps "")
  set(headers "")
  set(stems "")
  foreach(model IN LISTS ARG_MODELS)
    get_filename_component(model_path "${model}" ABSOLUTE)
    # the last extension only: robot.v2.toml gives robot.v2.hpp, as impactgen names it
    get_filename_component(stem "${model}" NAME_WLE)
    if(stem IN_LIST stems)
      message(FATAL_ERROR "impactgen_generate(${target}): two models named ${stem} would write "
                          "the same header ${stem}${ARG_SUFFIX}.hpp")
    endif()
    list(APPEND stems "${stem}")
    set(header "${ARG_OUTPUT_DIR}/${stem}${ARG_SUFFIX}.hpp")
    # the options as a file: a changed option reruns the command with every generator
    # (file(CONFIGURE) keeps the file's time when its text is unchanged)
    set(options_file "${ARG_OUTPUT_DIR}/.impactgen/${stem}${ARG_SUFFIX}.options")
    string(REPLACE ";" " " options_text "${options}")
    file(CONFIGURE OUTPUT "${options_file}" CONTENT "${options_text}\n" @ONLY)
    set(stamp "${ARG_OUTPUT_DIR}/.impactgen/${stem}${ARG_SUFFIX}.stamp")
    add_custom_command(
      OUTPUT "${stamp}"
      BYPRODUCTS "${header}"
      COMMAND "${generator}" generate -o "${ARG_OUTPUT_DIR}" ${options} -- "${model_path}"
      COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
      DEPENDS "${model_path}" "${options_file}" ${generator_depends}
      COMMENT "impactgen: generating ${stem}${ARG_SUFFIX}.hpp"
      VERBATIM)
    list(APPEND stamps "${stamp}")
    list(APPEND headers "${header}")
  endforeach()
  set_source_files_properties(${headers} PROPERTIES GENERATED TRUE)
  add_library(${target} INTERFACE ${stamps} ${headers})
  target_include_directories(${target} INTERFACE "${ARG_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE impactgen::runtime_headers)
endfunction()
