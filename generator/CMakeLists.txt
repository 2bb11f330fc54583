# The generator, one library per stage of the pipeline (docs/architecture.md), each depending
# only on the stages before it:
#   support -> model -> analysis -> symbolic -> codegen ; reference (model + runtime) ; cli
# and the impactgen command line tool (exported as impactgen::impactgen).
include("${PROJECT_SOURCE_DIR}/cmake/ImpactgenStage.cmake")

impactgen_add_stage(support DEPENDS PkgConfig::GINAC PkgConfig::CLN)
impactgen_add_stage(model DEPENDS impactgen::support PRIVATE_DEPENDS toml11::toml11)
impactgen_add_stage(analysis DEPENDS impactgen::model)
impactgen_add_stage(symbolic DEPENDS impactgen::model)
impactgen_add_stage(codegen DEPENDS impactgen::symbolic)
impactgen_add_stage(reference DEPENDS impactgen::model impactgen::runtime
                                      nlohmann_json::nlohmann_json)
impactgen_add_stage(cli DEPENDS impactgen::analysis impactgen::codegen impactgen::reference
                    PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

# every stage, for the tests, benchmarks and fuzzer that reach across them
add_library(impactgen_generator INTERFACE)
add_library(impactgen::generator ALIAS impactgen_generator)
target_link_libraries(impactgen_generator INTERFACE impactgen::cli)

add_executable(impactgen cli/main.cpp)
add_executable(impactgen::impactgen ALIAS impactgen)
set_target_properties(impactgen PROPERTIES CXX_EXTENSIONS OFF)
target_link_libraries(impactgen PRIVATE impactgen::cli impactgen_warnings)
