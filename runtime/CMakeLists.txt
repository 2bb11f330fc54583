# Header-only types for generated code (C++17, no dependencies): impactgen::runtime_headers.
add_library(impactgen_runtime_headers INTERFACE)
add_library(impactgen::runtime_headers ALIAS impactgen_runtime_headers)
set_target_properties(impactgen_runtime_headers PROPERTIES EXPORT_NAME runtime_headers)
target_include_directories(impactgen_runtime_headers INTERFACE
                           "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
                           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(impactgen_runtime_headers INTERFACE cxx_std_17)

# The generic Eigen path and the checks of the theorem: impactgen::runtime.
if(IMPACTGEN_BUILD_RUNTIME)
  add_library(impactgen_runtime STATIC
    src/generic_impact.cpp
    src/impact_checks.cpp
    src/mass_matrix_checks.cpp
    src/mass_matrix_impact.cpp
    src/mass_matrix_multi_contact.cpp
    src/lcp_solver.cpp
    src/multi_contact.cpp
  )
  add_library(impactgen::runtime ALIAS impactgen_runtime)
  set_target_properties(impactgen_runtime PROPERTIES EXPORT_NAME runtime CXX_EXTENSIONS OFF
                                                     POSITION_INDEPENDENT_CODE ON)
  target_compile_features(impactgen_runtime PUBLIC cxx_std_20)
  target_link_libraries(impactgen_runtime PUBLIC impactgen_runtime_headers Eigen3::Eigen
                                          PRIVATE $<BUILD_INTERFACE:impactgen_warnings>)
endif()
