# impactgen_warnings: the project's own compile flags, linked PRIVATE by its targets (never set
# globally, so a parent project's flags stay its own). Not installed.
add_library(impactgen_warnings INTERFACE)
target_compile_options(impactgen_warnings INTERFACE -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 false positive on std::string concatenation at -O2 (GCC bug 105651)
  target_compile_options(impactgen_warnings INTERFACE -Wno-restrict)
endif()
