# The model lists of the typed property suites, taken from the model folders (included by
# tests/CMakeLists.txt).
#
# impactgen_test_model_lists(<header> EXAMPLES <model.toml>... SCENES <model.toml>...)
# writes <header> at configure time: it includes every generated header (<stem>.hpp), specialises
# impactgen_test::ModelInfo (model_info.hpp: the model file) for
# each `struct Model`, and defines
#   ExampleModels      ::testing::Types<...> of every EXAMPLES model (the one-contact suites)
#   ExampleModelList   the same as an ::impactgen::TypeList<...>
#   SetModels          ::impactgen::TypeList<...> of every model (the impact-set suites run over
#                      their Model::ImpactSets)
#   V2ModelList        ::impactgen::TypeList<...> of the format v2 models of both (a top-level
#                      `coordinates` key), also in the lists above (the typed suites take M(q)
#                      through TestModel, model_adapter.hpp), for suites about v2 alone
#   RestitutionScenes  ::impactgen::TypeList<ScenePair<scene, base>...>: every SCENES model
#                      <base>_restitution whose <base> is listed too
# The namespace of a model is its top-level `name`, read from the file (a file without one, or
# two files with the same name, fail the configuration). file(CONFIGURE) rewrites the header only
# when its text changes, so reconfiguring recompiles nothing unless a model was added or removed.

# sets <out> to the top-level name = "<identifier>" of a model file (before its first table)
function(_impactgen_test_model_name out file)
  # only the name lines and the table headers: other lines could hold unbalanced brackets, which
  # CMake's list splitting would mis-read
  file(STRINGS "${file}" lines REGEX "^[ \t]*(name[ \t]*=|\\[)")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*\\[")
      break()  # the first table: the top-level keys are over
    endif()
    if(line MATCHES "^[ \t]*name[ \t]*=[ \t]*\"([A-Za-z_][A-Za-z0-9_]*)\"")
      set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR
          "${file}: no top-level name = \"<C++ identifier>\" before the first [table]; the test "
          "lists (tests/support/model_lists.cmake) use it as the generated namespace")
endfunction()

# sets <out> to TRUE when a model file is format v2: a top-level coordinates = [...] before its
# first table
function(_impactgen_test_model_is_v2 out file)
  file(STRINGS "${file}" lines REGEX "^[ \t]*(coordinates[ \t]*=|\\[)")
  set(${out} FALSE PARENT_SCOPE)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*\\[")
      return()  # the first table: the top-level keys are over
    endif()
    set(${out} TRUE PARENT_SCOPE)
    return()
  endforeach()
endfunction()

function(impactgen_test_model_lists header)
  cmake_parse_arguments(ARG "" "" "EXAMPLES;SCENES" ${ARGN})
  if(NOT ARG_EXAMPLES)
    message(FATAL_ERROR "impactgen_test_model_lists: no model in models/: the one-contact suites "
                        "need at least one")
  endif()
  set(includes "")
  set(infos "")
  set(examples "")
  set(all "")
  set(stems "")
  set(names "")
  set(v2_models "")
  foreach(kind IN ITEMS EXAMPLES SCENES)
    foreach(file IN LISTS ARG_${kind})
      get_filename_component(stem "${file}" NAME_WE)
      _impactgen_test_model_name(name "${file}")
      if(stem IN_LIST stems)
        message(FATAL_ERROR "${file}: another model file is also named ${stem}.toml; their "
                            "generated headers ${stem}.hpp would collide in the test lists")
      endif()
      if(name IN_LIST names)
        message(FATAL_ERROR "${file}: another model file also has name = \"${name}\"; their "
                            "namespaces would collide in the test lists")
      endif()
      list(APPEND stems "${stem}")
      list(APPEND names "${name}")
      set(name_of_${stem} "${name}")
      string(APPEND includes "#include \"${stem}.hpp\"\n")
      string(APPEND infos
             "template <>\n"
             "struct ModelInfo<::${name}::Model> {\n"
             "  static constexpr const char* kFile = \"${file}\";\n"
             "};\n\n")
      _impactgen_test_model_is_v2(is_v2 "${file}")
      if(is_v2)
        list(APPEND v2_models "::${name}::Model")
      endif()
      list(APPEND all "::${name}::Model")
      if(kind STREQUAL "EXAMPLES")
        list(APPEND examples "::${name}::Model")
      endif()
    endforeach()
  endforeach()
  set(pairs "")
  foreach(file IN LISTS ARG_SCENES)
    get_filename_component(stem "${file}" NAME_WE)
    if(stem MATCHES "^(.+)_restitution$" AND CMAKE_MATCH_1 IN_LIST stems)
      list(APPEND pairs "ScenePair<::${name_of_${stem}}::Model, ::${name_of_${CMAKE_MATCH_1}}::Model>")
    endif()
  endforeach()
  list(JOIN examples ",\n                                       " examples_text)
  list(JOIN all ",\n                                        " all_text)
  list(JOIN pairs ",\n    " pairs_text)
  list(JOIN v2_models ",\n                                          " v2_text)
  # quoted arguments: the semicolons of the C++ text are not list separators here
  string(CONCAT text
      "// Generated at configure time by tests/support/model_lists.cmake from models/*.toml and\n"
      "// tests/models/scenes/*.toml: do not edit. A model file added to either folder joins every\n"
      "// typed suite at the next build (the folders are globbed with CONFIGURE_DEPENDS).\n"
      "#pragma once\n\n"
      "#include <gtest/gtest.h>\n\n"
      "#include \"impactgen/impact_types.hpp\"\n"
      "#include \"model_info.hpp\"\n\n"
      "${includes}\n"
      "namespace impactgen_test {\n\n"
      "${infos}"
      "// every model of models/: the one-contact suites run over every contact of each\n"
      "using ExampleModels = ::testing::Types<${examples_text}>;\n"
      "// the same as a TypeList, to combine with other lists (type_lists.hpp)\n"
      "using ExampleModelList = ::impactgen::TypeList<${examples_text}>;\n\n"
      "// every model of models/ and tests/models/scenes/: the impact-set suites run over their\n"
      "// Model::ImpactSets\n"
      "using SetModels = ::impactgen::TypeList<${all_text}>;\n\n"
      "// every scene <base>_restitution.toml with its <base> model\n"
      "using RestitutionScenes = ::impactgen::TypeList<\n    ${pairs_text}>;\n\n"
      "// the format v2 models (generalized coordinates), also in the lists above\n"
      "using V2ModelList = ::impactgen::TypeList<${v2_text}>;\n\n"
      "}  // namespace impactgen_test\n")
  file(CONFIGURE OUTPUT "${header}" CONTENT "${text}" @ONLY)
endfunction()

# impactgen_test_fixture_list(<header> <model.toml>...) writes <header> at configure time: it
# includes the generated header of each model (<stem>.hpp) and defines RandomInputFixtures, the
# ::impactgen::TypeList<...> of their `struct Model`s (the fixtures of tests/models/random_inputs/).
function(impactgen_test_fixture_list header)
  set(includes "")
  set(models "")
  foreach(file IN LISTS ARGN)
    get_filename_component(stem "${file}" NAME_WE)
    _impactgen_test_model_name(name "${file}")
    string(APPEND includes "#include \"${stem}.hpp\"\n")
    list(APPEND models "::${name}::Model")
  endforeach()
  list(JOIN models ", " models_text)
  string(CONCAT text
      "// Generated at configure time by tests/support/model_lists.cmake from\n"
      "// tests/models/random_inputs/*.toml: do not edit.\n"
      "#pragma once\n\n"
      "#include \"impactgen/impact_types.hpp\"\n\n"
      "${includes}\n"
      "namespace impactgen_test {\n\n"
      "using RandomInputFixtures = ::impactgen::TypeList<${models_text}>;\n\n"
      "}  // namespace impactgen_test\n")
  file(CONFIGURE OUTPUT "${header}" CONTENT "${text}" @ONLY)
endfunction()
