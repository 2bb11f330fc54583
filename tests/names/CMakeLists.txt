# A model named with the generated code's own words (Model.toml) compiles under strict flags in
# c++17 and gnu++17 (where `linux` and `unix` are macros), after every header of headers.txt
# (those a controller includes, whose names models may not take), and runs.
impactgen_generate(impactgen_test_names MODELS "${CMAKE_CURRENT_SOURCE_DIR}/Model.toml")
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/headers.txt" controller_headers REGEX "^[^#]")
set(includes "")
foreach(header IN LISTS controller_headers)
  string(APPEND includes "#include <${header}>\n")
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/controller_headers.hpp"
     CONTENT "// tests/names/headers.txt, included before the generated header\n${includes}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/headers.txt")
foreach(extensions IN ITEMS OFF ON)
  set(target names_cxx17_extensions_${extensions})
  add_executable(${target} names.cpp)
  target_link_libraries(${target} PRIVATE impactgen_test_names)
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS ${extensions})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
                                           -fno-exceptions -fno-rtti)
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES PASS_REGULAR_EXPRESSION "Model: ok, set: [a-z_]+")
endforeach()
