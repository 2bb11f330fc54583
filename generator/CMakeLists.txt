# The generator's stages as a library (tests link it) and the impactgen command line tool.
add_library(impactgen_core STATIC
  atomic_file.cpp
  expression_parser.cpp
  model_reader.cpp
  model_checker.cpp
  rank_check.cpp
  symbolic_impact.cpp
  bilateral_projection.cpp
  cofactor_projection.cpp
  qr_projection.cpp
  expression_dag.cpp
  header_emitter.cpp
  reference_impact.cpp
  state_file.cpp
)
target_include_directories(impactgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impactgen_core PUBLIC PkgConfig::GINAC PkgConfig::CLN toml11::toml11
                                            nlohmann_json::nlohmann_json impactgen::runtime)

add_executable(impactgen main.cpp)
target_link_libraries(impactgen PRIVATE impactgen_core)
