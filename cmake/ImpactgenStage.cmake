# impactgen_add_stage(NAME DEPENDS <targets...>): one folder of generator/ as one static library,
# impactgen_<NAME> (alias impactgen::<NAME>), built from <NAME>/src/*.cpp. Its headers are
# <NAME>/include/impactgen/<NAME>/*.hpp, included as "impactgen/<NAME>/x.hpp"; a stage sees only
# the include folders of the stages it DEPENDS on, so the build refuses an include that points
# up the pipeline.
function(impactgen_add_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 stage "" "" "DEPENDS;PRIVATE_DEPENDS")
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp")
  add_library(impactgen_${name} STATIC ${sources})
  add_library(impactgen::${name} ALIAS impactgen_${name})
  set_target_properties(impactgen_${name} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_features(impactgen_${name} PUBLIC cxx_std_20)
  target_include_directories(impactgen_${name}
                             PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>")
  target_link_libraries(impactgen_${name} PUBLIC ${stage_DEPENDS}
                                          PRIVATE ${stage_PRIVATE_DEPENDS} impactgen_warnings)
  set_property(GLOBAL APPEND PROPERTY IMPACTGEN_STAGE_TARGETS impactgen_${name})
endfunction()
