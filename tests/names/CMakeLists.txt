# A model named with the generated code's own words (Model.toml) compiles under strict flags in
# c++17 and gnu++17 (where `linux` and `unix` are macros), and runs.
impactgen_generate(impactgen_test_names MODELS "${CMAKE_CURRENT_SOURCE_DIR}/Model.toml")
foreach(extensions IN ITEMS OFF ON)
  set(target names_cxx17_extensions_${extensions})
  add_executable(${target} names.cpp)
  target_link_libraries(${target} PRIVATE impactgen_test_names)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS ${extensions})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
                                           -fno-exceptions -fno-rtti)
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES PASS_REGULAR_EXPRESSION "Model: ok, set: [a-z_]+")
endforeach()
