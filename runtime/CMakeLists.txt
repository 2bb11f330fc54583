# Header-only types for generated code (C++17, no dependencies).
add_library(impactgen_runtime_headers INTERFACE)
add_library(impactgen::runtime_headers ALIAS impactgen_runtime_headers)
target_include_directories(impactgen_runtime_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(impactgen_runtime_headers INTERFACE cxx_std_17)

# The generic Eigen path and the checks of the theorem.
add_library(impactgen_runtime STATIC
  src/generic_impact.cpp
  src/impact_checks.cpp
  src/lcp_solver.cpp
  src/multi_contact.cpp
)
add_library(impactgen::runtime ALIAS impactgen_runtime)
target_link_libraries(impactgen_runtime PUBLIC impactgen_runtime_headers Eigen3::Eigen)
