# The generator's stages as a library (tests link it) and the impactgen command line tool
# (exported as impactgen::impactgen).
add_library(impactgen_core STATIC
  atomic_file.cpp
  text_escape.cpp
  cxx_names.cpp
  bounded_evalf.cpp
  bounded_read.cpp
  decimal_literal.cpp
  expression_parser.cpp
  model_reader.cpp
  expression_checks.cpp
  model_checker.cpp
  scene_selection.cpp
  rank_check.cpp
  symbolic_impact.cpp
  symbolic_functions.cpp
  strategy_choice.cpp
  bilateral_projection.cpp
  cofactor_projection.cpp
  qr_projection.cpp
  householder_projection.cpp
  expression_dag.cpp
  template_printer.cpp
  header_emitter.cpp
  reference_impact.cpp
  exact_sign.cpp
  state_file.cpp
  state_check.cpp
  utf8.cpp
)
set_target_properties(impactgen_core PROPERTIES CXX_EXTENSIONS OFF)
target_compile_features(impactgen_core PUBLIC cxx_std_20)
target_include_directories(impactgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impactgen_core PUBLIC PkgConfig::GINAC PkgConfig::CLN toml11::toml11
                                            nlohmann_json::nlohmann_json impactgen::runtime
                                     PRIVATE impactgen_warnings)

add_executable(impactgen main.cpp)
add_executable(impactgen::impactgen ALIAS impactgen)
set_target_properties(impactgen PROPERTIES CXX_EXTENSIONS OFF)
target_link_libraries(impactgen PRIVATE impactgen_core impactgen_warnings)
